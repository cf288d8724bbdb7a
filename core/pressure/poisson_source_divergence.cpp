#include "pressure/poisson_source_divergence.hpp"

#include "operators/velocity_operators.hpp"

namespace mps {

void PoissonSourceDivergence::compute(const PressureContext& context, std::vector<double>& source) const {
  density_term_.compute(context, source);
  velocity_divergence(context.particles, context.neighbours, context.kernel, context.scales.gradient,
                      context.velocity, divergence_, shares_);
  const double factor = divergence_weight_ * context.density / context.dt;
  const long n = static_cast<long>(source.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (context.particles.carries_pressure(i)) source[i] += factor * divergence_[i];
  }
}

}  // namespace mps
