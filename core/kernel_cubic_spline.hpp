// Eq. 7, Shao & Lo (2003): the cubic B-spline of SPH with h = re/2 (EQUATIONS.md form):
// w = C [1 - 6 q^2 + 6 q^3] for q = r/re < 1/2, w = C 2 (1 - q)^3 for 1/2 <= q < 1, i.e. the
// printed 10/(7 pi re^2)(2 - 2q)^3 branch. C = 40/(7 pi re^2) in 2D and 8/(pi re^3) in 3D make
// the integral 1 (eq. 9); the prefactor cancels through n0 anyway.
#pragma once
#include "kernel.hpp"

namespace mps {

class KernelCubicSpline final : public ProfileKernel {
 public:
  explicit KernelCubicSpline(int dimension) : dimension_(dimension) {}

 protected:
  Profile profile(double q) const override;
  double amplitude(double re) const override;

 private:
  int dimension_;
};

}  // namespace mps
