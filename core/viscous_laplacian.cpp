#include "viscous_laplacian.hpp"

namespace mps {

void LaplacianStandard::apply(const Particles& particles, const NeighbourSearch& neighbours,
                              const Kernel& kernel, const OperatorScale& scale,
                              std::vector<Vec3>& laplacian) const {
  const long n = static_cast<long>(particles.size());
  const double factor = 2.0 * particles.dimension / (scale.lambda * scale.n0);
  laplacian.assign(n, Vec3::Zero());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (!particles.is_fluid(i)) continue;
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
      const int j = neighbours.neighbour(k);
      const double r = neighbours.distance(k);
      if (r >= scale.re || particles.type[j] == ParticleType::lost) continue;
      sum += kernel.weight(r, scale.re) * (particles.velocity[j] - particles.velocity[i]);
    }
    laplacian[i] = factor * sum;
  }
}

}  // namespace mps
