// Weight functions w(r) of MPS (review eqs. 3-7). A kernel is zero for r >= re.
#pragma once
#include <memory>
#include <string>

namespace mps {

class Kernel {
 public:
  virtual ~Kernel() = default;
  virtual double weight(double r, double re) const = 0;
  // dw/dr, used by the higher-order operators (eqs. 20, 21, 26).
  virtual double derivative(double r, double re) const = 0;
  // d2w/dr2, used by the higher-order Laplacian of eq. 20.
  virtual double second_derivative(double r, double re) const = 0;
};

// A kernel written in q = r/re: w(r) = amplitude(re) f(q) for q < 1 (eqs. 4-7), so each
// kernel states its shape f, f', f'' once and the chain rule gives w' and w''.
class ProfileKernel : public Kernel {
 public:
  double weight(double r, double re) const final;
  double derivative(double r, double re) const final;
  double second_derivative(double r, double re) const final;

 protected:
  struct Profile {
    double f = 0.0;    // f(q)
    double df = 0.0;   // df/dq
    double d2f = 0.0;  // d2f/dq2
  };
  virtual Profile profile(double q) const = 0;
  // Normalisation prefactor; it cancels through n0 in every MPS operator.
  virtual double amplitude(double re) const;
};

}  // namespace mps
