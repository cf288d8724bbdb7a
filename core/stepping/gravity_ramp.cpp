#include "stepping/gravity_ramp.hpp"

#include <cmath>

namespace mps {

double gravity_ramp_factor(double time, double ramp_time) {
  if (ramp_time <= 0.0 || time >= ramp_time) return 1.0;
  if (time <= 0.0) return 0.0;
  const double pi = std::acos(-1.0);
  return 0.5 * (std::sin((time / ramp_time - 0.5) * pi) + 1.0);
}

}  // namespace mps
