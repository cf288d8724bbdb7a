#include "kernel_cubic_spline.hpp"

#include <cmath>

namespace mps {

ProfileKernel::Profile KernelCubicSpline::profile(double q) const {
  if (q < 0.5) return {1.0 - 6.0 * q * q + 6.0 * q * q * q, -12.0 * q + 18.0 * q * q, -12.0 + 36.0 * q};
  const double s = 1.0 - q;
  return {2.0 * s * s * s, -6.0 * s * s, 12.0 * s};
}

double KernelCubicSpline::amplitude(double re) const {
  return dimension_ == 3 ? 8.0 / (M_PI * re * re * re) : 40.0 / (7.0 * M_PI * re * re);
}

}  // namespace mps
