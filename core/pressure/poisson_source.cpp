#include "pressure/poisson_source.hpp"

namespace mps {

void PoissonSourcePnd::compute(const PressureContext& context, std::vector<double>& source) const {
  const Particles& p = context.particles;
  const double n0 = context.scales.number_density.n0;
  const double factor = -relaxation_ * context.density / (context.dt * context.dt);
  const long n = static_cast<long>(p.size());
  source.resize(n);  // each element written below, on the threads (no serial fill first)
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    source[i] = p.carries_pressure(i) ? factor * (p.number_density[i] - n0) / n0 : 0.0;
  }
}

}  // namespace mps
