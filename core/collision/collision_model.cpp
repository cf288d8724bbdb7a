#include "collision/collision_model.hpp"

#include <limits>

#include "parallel/particle_shares.hpp"

namespace mps {

void PairCollision::apply(Particles& particles, const NeighbourSearch& neighbours, double dt, bool at_predicted) {
  const long n = static_cast<long>(particles.size());
  change_.resize(n);  // each element written below, on the threads (no serial fill first)
  // Positions at r^n are tested where the step takes them; the search at r^n holds every pair that
  // can meet within `distance` there while each moves less than (re - distance)/2: a Courant
  // number below 0.8 at re = 2.1 l0.
  const double ahead = at_predicted ? 0.0 : dt;
  const double factor = 0.5 * (1.0 + restitution_);
  for_each_particle(shares_, n, [&](long i) {
    if (!particles.is_fluid(i)) {
      change_[i] = Vec3::Zero();
      return;
    }
    const Vec3 xi = particles.position[i] + ahead * particles.velocity[i];
    Vec3 du = wall_change(particles, neighbours, i, xi);
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
      const int j = neighbours.neighbour(k);
      if (!collides_with(particles.type[j])) continue;
      const Vec3 rij = particles.position[j] + ahead * particles.velocity[j] - xi;
      const double r = rij.norm();
      if (r >= distance_ || r <= 0.0) continue;
      const Vec3 normal = rij / r;
      const double approach = (particles.velocity[j] - particles.velocity[i]).dot(normal);
      if (approach < 0.0) du += factor * approach * normal;
    }
    change_[i] = du;
  });
  const double shift = at_predicted ? dt : 0.0;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    particles.velocity[i] += change_[i];
    particles.position[i] += shift * change_[i];
  }
}

void CollisionWallSurface::after_correction(Particles& particles, const NeighbourSearch& neighbours, double dt) {
  const long n = static_cast<long>(particles.size());
  // Each particle reads only its own position and the fixed walls': no pass of its own is needed.
  for_each_particle(wall_shares_, n, [&](long i) {
    if (!particles.is_fluid(i)) return;
    const Vec3 du = wall_change(particles, neighbours, i, particles.position[i]);
    particles.velocity[i] += du;
    particles.position[i] += dt * du;
  });
}

// The normal where i stands, its distance from the wall at xi.
Vec3 CollisionWallSurface::wall_change(const Particles& particles, const NeighbourSearch& neighbours, std::size_t i,
                                       const Vec3& xi) const {
  const double radius = normal_radius_;
  Vec3 outward = Vec3::Zero();  // sum of w (x_j - x_i) over the wall and dummy neighbours
  double nearest = std::numeric_limits<double>::max();
  Vec3 from_nearest = Vec3::Zero();
  for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
    const int j = neighbours.neighbour(k);
    const ParticleType t = particles.type[j];
    if (t != ParticleType::wall && t != ParticleType::dummy) continue;
    const Vec3 to_j = particles.position[j] - particles.position[i];
    const double r = to_j.norm();
    if (r < radius) outward += (1.0 - r / radius) * (1.0 - r / radius) * to_j;
    const Vec3 from_j = xi - particles.position[j];
    if (from_j.squaredNorm() < nearest) {
      nearest = from_j.squaredNorm();
      from_nearest = from_j;
    }
  }
  const double length = outward.norm();
  if (length <= 0.0) return Vec3::Zero();
  const Vec3 normal = -outward / length;
  const double normal_speed = particles.velocity[i].dot(normal);
  if (from_nearest.dot(normal) >= surface_offset_ || normal_speed >= 0.0) return Vec3::Zero();
  return -(1.0 + restitution()) * normal_speed * normal;
}

}  // namespace mps
