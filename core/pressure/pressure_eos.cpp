#include "pressure/pressure_eos.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

PressureStats PressureEos::compute(PressureContext& context) {
  PhaseTimer::Scope scope(context.timer, "pressure_assembly");
  Particles& p = context.particles;
  const double n0 = context.scales.number_density.n0;
  const double stiffness = context.density * sound_speed_ * sound_speed_ / kTaitExponent;
  const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const bool has_pressure = p.carries_pressure(i) && !p.free_surface[i];
    p.pressure[i] =
        has_pressure ? std::max(0.0, stiffness * (std::pow(p.number_density[i] / n0, kTaitExponent) - 1.0)) : 0.0;
  }
  return PressureStats{};
}

}  // namespace mps
