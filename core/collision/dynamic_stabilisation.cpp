#include "collision/dynamic_stabilisation.hpp"

#include "parallel/particle_shares.hpp"

namespace mps {

namespace {

// rho_j/(rho_i + rho_j) of the DS paper, equal densities: 1/2 for every partner, the wall and dummy
// particles included, which do not move (not a partner: a lost particle).
double share(ParticleType partner) { return partner == ParticleType::lost ? 0.0 : 0.5; }

}  // namespace

void DynamicStabilisation::after_correction(Particles& particles, const NeighbourSearch& neighbours, double dt) {
  const long n = static_cast<long>(particles.size());
  change_.resize(n);  // each element written below, on the threads (no serial fill first)
  // All changes from the positions at r^{n+1} before any particle moves (pairwise antisymmetric).
  for_each_particle(shares_, n, [&](long i) {
    if (!particles.is_fluid(i)) {
      change_[i] = Vec3::Zero();
      return;
    }
    Vec3 du = Vec3::Zero();
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
      const int j = neighbours.neighbour(k);
      const Vec3 rij = particles.position[j] - particles.position[i];
      const double r = rij.norm();
      if (r >= distance_ || r <= 0.0) continue;
      du -= share(particles.type[j]) * (distance_ - r) / dt * (rij / r);
    }
    change_[i] = du;
  });
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    particles.velocity[i] += change_[i];
    particles.position[i] += dt * change_[i];
  }
}

}  // namespace mps
