// Eq. 7, Shao & Lo (2003): the cubic B-spline of SPH with h = re/2 (EQUATIONS.md form):
// w = C [1 - 6 q^2 + 6 q^3] for q = r/re < 1/2, w = C 2 (1 - q)^3 for 1/2 <= q < 1, i.e. the
// printed 10/(7 pi re^2)(2 - 2q)^3 branch. C = 40/(7 pi re^2) in 2D and 8/(pi re^3) in 3D make
// the integral 1 (eq. 9); the prefactor cancels through n0 anyway.
#pragma once
#include <cmath>

#include "kernels/kernel.hpp"

namespace mps {

class KernelCubicSpline final : public ProfileKernel<KernelCubicSpline> {
 public:
  explicit KernelCubicSpline(int dimension) : dimension_(dimension) {}
  KernelProfile profile(double q) const {
    if (q < 0.5) return {1.0 - 6.0 * q * q + 6.0 * q * q * q, -12.0 * q + 18.0 * q * q, -12.0 + 36.0 * q};
    const double s = 1.0 - q;
    return {2.0 * s * s * s, -6.0 * s * s, 12.0 * s};
  }
  double amplitude(double re) const {
    return dimension_ == 3 ? 8.0 / (M_PI * re * re * re) : 40.0 / (7.0 * M_PI * re * re);
  }

 private:
  int dimension_;
};

}  // namespace mps
