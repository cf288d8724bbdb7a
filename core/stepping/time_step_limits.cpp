#include "stepping/time_step_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mps {

double estimated_max_speed(const Particles& particles, const Vec3& gravity) {
  const double g = gravity.norm();
  const Vec3 up = g > 0.0 ? Vec3(-gravity / g) : Vec3::UnitY();
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  double fastest = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!particles.is_fluid(i)) continue;
    const double h = particles.position[i].dot(up);
    lowest = std::min(lowest, h);
    highest = std::max(highest, h);
    fastest = std::max(fastest, particles.velocity[i].norm());
  }
  const double height = highest > lowest ? highest - lowest : 0.0;
  return std::max(std::sqrt(2.0 * g * height), fastest);
}

int blow_up_courant_limit(const CaseSpec& spec) {
  constexpr int kDefaultWallLayers = 2;
  int fewest = std::numeric_limits<int>::max();
  for (const auto& tank : spec.tanks) fewest = std::min(fewest, tank.wall_layers);
  for (const auto& box : spec.solid_boxes) fewest = std::min(fewest, box.wall_layers);
  for (const auto& solid : spec.mesh_solids) fewest = std::min(fewest, solid.wall_layers);
  return fewest == std::numeric_limits<int>::max() ? kDefaultWallLayers : fewest;
}

double courant_time_step(double courant, double l0, double speed) {
  return speed > 0.0 ? courant * l0 / speed : std::numeric_limits<double>::infinity();
}

std::vector<std::string> time_step_warnings(const CaseSpec& spec, const Particles& particles,
                                            const OperatorScale& laplacian, double sound_speed) {
  std::vector<std::string> warnings;
  if (spec.time.adaptive) return warnings;  // its steps keep the three bounds by construction (next_dt)
  const double dt = spec.time.dt;
  const double l0 = spec.l0;
  const auto say = [&](auto&&... parts) {
    std::ostringstream line;
    line.precision(3);
    (line << ... << parts);
    warnings.push_back(line.str());
  };
  const double speed = estimated_max_speed(particles, spec.physics.gravity);
  const double courant = speed * dt / l0;
  if (courant > kCourantWarning) {
    // The preset's measured limit lies above the generic one: said on the same line, one line a bound.
    std::ostringstream preset;
    preset.precision(3);
    if (spec.preset_stable_courant > 0.0 && courant > spec.preset_stable_courant) {
      preset << "; it is above preset " << spec.preset << "'s largest stable " << spec.preset_stable_courant
             << " too (docs/stability.md, coarse dam break): dt <= "
             << courant_time_step(spec.preset_stable_courant, l0, speed) << " s";
    }
    say("time.dt: Courant number about ", courant, " (u_max ~ sqrt(2 g H) = ", speed, " m/s) is above ",
        kCourantWarning, "; dt <= ", courant_time_step(kCourantWarning, l0, speed), " s keeps it", preset.str());
  }
  const int d = spec.dimension;
  const double nu = spec.physics.viscosity;
  if (nu * dt > laplacian.lambda / (2.0 * d)) {
    say("time.dt: viscous bound nu dt <= lambda/(2d) violated (", nu * dt, " > ", laplacian.lambda / (2.0 * d),
        " m2); dt <= ", laplacian.lambda / (2.0 * d * nu), " s keeps it");
  }
  const double acoustic = sound_speed * dt / l0;
  if (acoustic > kAcousticCourantWarning) {
    say("time.dt: acoustic Courant number c0 dt/l0 = ", acoustic, " is above ", kAcousticCourantWarning,
        "; dt <= ", kAcousticCourantWarning * l0 / sound_speed, " s keeps it");
  }
  return warnings;
}

}  // namespace mps
