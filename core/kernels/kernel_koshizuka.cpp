#include "kernels/kernel_koshizuka.hpp"

#include <algorithm>

namespace mps {

namespace {
// The weight is singular at r = 0; codes clamp r at a small fraction of re
// (EQUATIONS.md, eq. 3) so that two particles on top of each other stay finite.
constexpr double kMinimumDistanceFraction = 0.005;
}  // namespace

double KernelKoshizuka::weight(double r, double re) const {
  if (r >= re) return 0.0;
  return re / std::max(r, kMinimumDistanceFraction * re) - 1.0;
}

void KernelKoshizuka::weights(const double* r, std::size_t count, double re, double* w) const {
  for (std::size_t k = 0; k < count; ++k) w[k] = weight(r[k], re);
}

double KernelKoshizuka::derivative(double r, double re) const {
  if (r >= re) return 0.0;
  const double rc = std::max(r, kMinimumDistanceFraction * re);
  return -re / (rc * rc);
}

double KernelKoshizuka::second_derivative(double r, double re) const {
  if (r >= re) return 0.0;
  const double rc = std::max(r, kMinimumDistanceFraction * re);
  return 2.0 * re / (rc * rc * rc);
}

}  // namespace mps
