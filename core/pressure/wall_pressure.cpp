#include "pressure/wall_pressure.hpp"

namespace mps {

void WallPressureHydrostatic::apply(Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                                    const OperatorScale& scale, double density, const Vec3& gravity) const {
  const long n = static_cast<long>(particles.size());
  extrapolated_.resize(n);  // the walls' elements written below, on the threads (no serial fill first)
  const PairWeights weight = neighbours.weights(kernel, scale.re);
  // Two passes: every wall value is made from the fluid's pressure alone, none from another wall's.
  for_each_particle(shares_, n, [&](long i) {
    if (particles.type[i] != ParticleType::wall) return;
    double weights = 0.0, sum = 0.0;
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
      const int j = neighbours.neighbour(k);
      if (!particles.is_fluid(j)) continue;
      const double w = weight(particles.position, i, k);
      weights += w;
      sum += w * (particles.pressure[j] + density * gravity.dot(particles.position[i] - particles.position[j]));
    }
    extrapolated_[i] = weights > 0.0 ? sum / weights : 0.0;
  });
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (particles.type[i] == ParticleType::wall) particles.pressure[i] = extrapolated_[i];
  }
}

}  // namespace mps
