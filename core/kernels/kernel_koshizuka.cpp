#include "kernels/kernel_koshizuka.hpp"

#include <algorithm>

namespace mps {

namespace {
// The weight is singular at r = 0; codes clamp r at a small fraction of re
// (EQUATIONS.md, eq. 3) so that two particles on top of each other stay finite.
constexpr double kMinimumDistanceFraction = 0.005;

// Here, not in weight(): in a shared library a call to the exported weight() is not inlined (it
// could be interposed), and weights() calling it per pair was 14 % of a paper-original step (issue 27).
inline double koshizuka_weight(double r, double re) {
  if (r >= re) return 0.0;
  return re / std::max(r, kMinimumDistanceFraction * re) - 1.0;
}
}  // namespace

double KernelKoshizuka::weight(double r, double re) const { return koshizuka_weight(r, re); }

void KernelKoshizuka::weights(const double* r, std::size_t count, double re, double* w) const {
  for (std::size_t k = 0; k < count; ++k) w[k] = koshizuka_weight(r[k], re);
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
