#include "collision_model.hpp"

namespace mps {

void CollisionKoshizuka::apply(Particles& particles, const NeighbourSearch& neighbours, double dt) {
  const long n = static_cast<long>(particles.size());
  change_.assign(n, Vec3::Zero());
  const double factor = 0.5 * (1.0 + restitution_);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (!particles.is_fluid(i)) continue;
    Vec3 du = Vec3::Zero();
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
      const int j = neighbours.neighbour(k);
      const double r = neighbours.distance(k);
      if (r >= distance_ || r <= 0.0 || particles.type[j] == ParticleType::lost) continue;
      const Vec3 normal = (particles.position[j] - particles.position[i]) / r;
      const double approach = (particles.velocity[j] - particles.velocity[i]).dot(normal);
      if (approach < 0.0) du += factor * approach * normal;
    }
    change_[i] = du;
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    particles.velocity[i] += change_[i];
    particles.position[i] += dt * change_[i];
  }
}

}  // namespace mps
