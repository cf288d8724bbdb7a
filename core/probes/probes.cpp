#include "probes/probes.hpp"

#include <Eigen/Geometry>  // cross()
#include <cmath>
#include <limits>
#include <sstream>

#include "model/cell_order.hpp"
#include "model/errors.hpp"
#include "probes/water_height.hpp"

namespace mps {

namespace {

constexpr int kSamplesPerRadius = 10;

std::size_t nearest_wall_particle(const Particles& particles, const Vec3& point) {
  std::size_t best = particles.size();
  double best_distance = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.type[i] != ParticleType::wall) continue;
    const double d = (particles.position[i] - point).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

// Evenly spaced points of the sensor face: a segment (2D) or a disc (3D) normal to `normal`.
std::vector<Vec3> face_points(const ProbeSpec& spec, int dimension) {
  const Vec3 n = spec.normal.normalized();
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = dimension == 2 ? Vec3(-n.y(), n.x(), 0.0) : n.cross(helper).normalized();
  const Vec3 t2 = n.cross(t1);
  const double step = spec.sensor_radius / kSamplesPerRadius;
  std::vector<Vec3> points;
  const int reach_2 = dimension == 3 ? kSamplesPerRadius : 0;
  for (int a = -kSamplesPerRadius; a <= kSamplesPerRadius; ++a) {
    for (int b = -reach_2; b <= reach_2; ++b) {
      if (a * a + b * b > kSamplesPerRadius * kSamplesPerRadius) continue;
      points.push_back(spec.position + a * step * t1 + b * step * t2);
    }
  }
  return points;
}

// The wall particles a wall_pressure probe reads: the nearest to its point and, with a sensor
// radius, the nearest to each sample of its face.
void find_wall_particles(const ProbeSpec& spec, const Particles& particles, double reach, std::size_t& nearest,
                         std::vector<std::size_t>& face_samples) {
  nearest = nearest_wall_particle(particles, spec.position);
  if (nearest == particles.size()) {
    throw InputError("probes." + spec.name + ": the case has no wall particle for the probe to read");
  }
  const double distance = (particles.position[nearest] - spec.position).norm();
  if (distance > spec.sensor_radius + reach) {
    std::ostringstream why;
    why << "probes." << spec.name << ": the nearest wall particle is " << distance
        << " m from the probe's position, farther than its sensor radius plus a lattice cell's diagonal (" << spec.sensor_radius + reach
        << " m): place the probe on a wall";
    throw InputError(why.str());
  }
  if (spec.sensor_radius > 0.0) {
    for (const Vec3& x : face_points(spec, particles.dimension)) {
      face_samples.push_back(nearest_wall_particle(particles, x));
    }
  }
}

}  // namespace

ProbeSet::ProbeSet(const std::vector<ProbeSpec>& specs, const Particles& particles, double reach) {
  for (const auto& spec : specs) {
    Probe probe{spec, particles.size(), {}};
    if (spec.kind == ProbeKind::wall_pressure) find_wall_particles(spec, particles, reach, probe.nearest, probe.face_samples);
    probes_.push_back(std::move(probe));
  }
  scene_probes_ = probes_;
}

void ProbeSet::follow(const Particles& particles) {
  const std::vector<std::int32_t> place = place_of_id(particles.id);
  const auto now = [&](std::size_t scene_index) { return static_cast<std::size_t>(place.at(scene_index)); };
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    if (probes_[p].spec.kind != ProbeKind::wall_pressure) continue;
    probes_[p].nearest = now(scene_probes_[p].nearest);
    for (std::size_t s = 0; s < probes_[p].face_samples.size(); ++s) {
      probes_[p].face_samples[s] = now(scene_probes_[p].face_samples[s]);
    }
  }
}

std::vector<std::string> ProbeSet::columns() const {
  std::vector<std::string> names;
  for (const auto& p : probes_) {
    names.push_back(p.spec.name);
    if (!p.face_samples.empty()) names.push_back(p.spec.name + "_sensor");
  }
  return names;
}

std::vector<double> ProbeSet::read(const Particles& particles) const {
  std::vector<double> values;
  for (const auto& p : probes_) {
    if (p.spec.kind == ProbeKind::water_height) {
      values.push_back(water_height(particles, p.spec.position, p.spec.up, p.spec.spacing));
      continue;
    }
    values.push_back(particles.pressure[p.nearest]);
    if (p.face_samples.empty()) continue;
    double sum = 0.0;
    for (std::size_t i : p.face_samples) sum += particles.pressure[i];
    values.push_back(sum / static_cast<double>(p.face_samples.size()));
  }
  return values;
}

}  // namespace mps
