#include "probes/water_height.hpp"

#include <algorithm>
#include <vector>

namespace mps {

namespace {
constexpr double kRadiusInL0 = 1.0;  // the gauge column's radius (water_height.hpp)
constexpr double kGapInL0 = 2.0;     // the widest gap still inside the water
}  // namespace

double water_height(const Particles& particles, const Vec3& foot, const Vec3& up, double l0) {
  const double radius2 = kRadiusInL0 * kRadiusInL0 * l0 * l0 * (1.0 + 1e-9);  // l0 itself is inside
  std::vector<double> elevations;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!particles.is_fluid(i)) continue;
    const Vec3 r = particles.position[i] - foot;
    const double e = r.dot(up);
    if (e >= 0.0 && (r - e * up).squaredNorm() <= radius2) elevations.push_back(e);  // above the foot
  }
  std::sort(elevations.begin(), elevations.end());
  double top = 0.0;
  bool wet = false;
  for (double e : elevations) {
    if (e > top + kGapInL0 * l0) break;
    top = std::max(top, e);
    wet = true;
  }
  return wet ? top + 0.5 * l0 : 0.0;
}

}  // namespace mps
