#include "operators/free_surface.hpp"

#include "kernels/reference_values.hpp"

namespace mps {

namespace {
// Lee et al. (2011): below this share of n0 a particle is on the surface whatever its count;
// above it (and below beta), it is on the surface when it has fewer than this share of N0.
constexpr double kSurelySurface = 0.80;
constexpr double kCountShare = 0.85;
}  // namespace

void FreeSurfacePndBeta::flag(Particles& particles, const NeighbourSearch&, const OperatorScale& scale) const {
  const long n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    particles.free_surface[i] = particles.carries_pressure(i) && particles.number_density[i] < beta_ * scale.n0;
  }
}

FreeSurfaceNeighbourCount::FreeSurfaceNeighbourCount(double beta, double re_over_l0, int dimension)
    : beta_(beta), lattice_count_(lattice_sum(re_over_l0, 1.0, dimension, [](const Vec3&, double) { return 1.0; })) {}

void FreeSurfaceNeighbourCount::flag(Particles& particles, const NeighbourSearch& neighbours,
                                     const OperatorScale& scale) const {
  const long n = static_cast<long>(particles.size());
  for_each_particle(shares_, n, [&](long i) {
    const double density = particles.number_density[i];
    bool surface = false;
    if (particles.carries_pressure(i) && density < beta_ * scale.n0) {
      int count = 0;
      for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
        count += particles.type[neighbours.neighbour(k)] != ParticleType::lost;
      }
      surface = density < kSurelySurface * scale.n0 || count < kCountShare * lattice_count_;
    }
    particles.free_surface[i] = surface;
  });
}

}  // namespace mps
