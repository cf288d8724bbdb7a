// Weight functions w(r) of MPS (review eqs. 3-7). A kernel is zero for r >= re.
#pragma once
#include <cstddef>

namespace mps {

class Kernel {
 public:
  virtual ~Kernel() = default;
  virtual double weight(double r, double re) const = 0;
  // w[k] = weight(r[k], re) for k < count: the neighbour search stores a particle's pair weights
  // in one call, the kernel inlined in its loop (a virtual call per pair cost a tenth of a step).
  virtual void weights(const double* r, std::size_t count, double re, double* w) const = 0;
  // dw/dr, used by the higher-order operators (eqs. 20, 21, 26).
  virtual double derivative(double r, double re) const = 0;
  // d2w/dr2, used by the higher-order Laplacian of eq. 20.
  virtual double second_derivative(double r, double re) const = 0;
};

// f(q), df/dq and d2f/dq2 of a kernel's shape at q = r/re.
struct KernelProfile {
  double f = 0.0;
  double df = 0.0;
  double d2f = 0.0;
};

// A kernel written in q = r/re: w(r) = amplitude(re) f(q) for q < 1 (eqs. 4-7), so each kernel
// (Shape, which derives from ProfileKernel<Shape>) states its shape f, f', f'' once as
// profile(q) and the chain rule gives w' and w''. Shape may hide amplitude(re), the normalisation
// prefactor; it cancels through n0 in every MPS operator. Shape's functions are called directly,
// not through the vtable, so the compiler inlines them.
template <typename Shape>
class ProfileKernel : public Kernel {
 public:
  double weight(double r, double re) const final {
    if (r >= re) return 0.0;
    return shape().amplitude(re) * shape().profile(r / re).f;
  }
  void weights(const double* r, std::size_t count, double re, double* w) const final {
    for (std::size_t k = 0; k < count; ++k) w[k] = weight(r[k], re);
  }
  double derivative(double r, double re) const final {
    if (r >= re) return 0.0;
    return shape().amplitude(re) * shape().profile(r / re).df / re;
  }
  double second_derivative(double r, double re) const final {
    if (r >= re) return 0.0;
    return shape().amplitude(re) * shape().profile(r / re).d2f / (re * re);
  }
  double amplitude(double) const { return 1.0; }

 private:
  const Shape& shape() const { return static_cast<const Shape&>(*this); }
};

}  // namespace mps
