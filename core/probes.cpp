#include "probes.hpp"

#include <limits>

#include "errors.hpp"

namespace mps {

ProbeSet::ProbeSet(const std::vector<ProbeSpec>& specs, const Particles& particles) {
  for (const auto& spec : specs) {
    Probe probe{spec.name, particles.size(), {}};
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (particles.type[i] != ParticleType::wall) continue;
      const double d = (particles.position[i] - spec.position).norm();
      if (d < best) {
        best = d;
        probe.nearest = i;
      }
      if (spec.sensor_radius > 0.0 && d <= spec.sensor_radius) probe.sensor.push_back(i);
    }
    if (probe.nearest == particles.size()) {
      throw InputError("probes." + spec.name + ": the case has no wall particle for the probe to read");
    }
    if (spec.sensor_radius > 0.0 && probe.sensor.empty()) probe.sensor.push_back(probe.nearest);
    probes_.push_back(std::move(probe));
  }
}

std::vector<std::string> ProbeSet::columns() const {
  std::vector<std::string> names;
  for (const auto& p : probes_) {
    names.push_back(p.name);
    if (!p.sensor.empty()) names.push_back(p.name + "_sensor");
  }
  return names;
}

std::vector<double> ProbeSet::read(const Particles& particles) const {
  std::vector<double> values;
  for (const auto& p : probes_) {
    values.push_back(particles.pressure[p.nearest]);
    if (p.sensor.empty()) continue;
    double sum = 0.0;
    for (std::size_t i : p.sensor) sum += particles.pressure[i];
    values.push_back(sum / static_cast<double>(p.sensor.size()));
  }
  return values;
}

}  // namespace mps
