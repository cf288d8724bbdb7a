#include "collision/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "parallel/particle_shares.hpp"

namespace mps {

namespace {

// The unit normal of the pair where it first comes within `distance` in the step: s the pair's
// separation r_j - r_i at the step's start, d its change over the step, dt (u_j - u_i). A pair that
// separates over the whole step, or that passes farther than `distance`, has none. Linear motion
// makes |s + t d| convex in t: a pair separating at the start separates all step.
bool contact_normal(const Vec3& s, const Vec3& d, double distance, Vec3& normal) {
  const double b = s.dot(d);
  if (b >= 0.0) return false;
  const double c = s.squaredNorm() - distance * distance;
  double t = 0.0;  // already within the distance at the start
  if (c > 0.0) {
    const double a = d.squaredNorm();
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;
    t = (-b - std::sqrt(disc)) / a;
    if (t > 1.0) return false;
  }
  const Vec3 contact = s + t * d;
  const double r = contact.norm();
  if (r <= 0.0) return false;
  normal = contact / r;
  return true;
}

// A pair whose separation s at the step's start exceeds distance + |d| cannot come within the distance
// over the step; |s|^2 >= 2 (distance^2 + |d|^2) >= (distance + |d|)^2 says so without a square root
// (with a margin far above the rounding of contact_normal's tests, so that it drops only pairs that
// contact_normal would drop: the results do not change). Almost every listed pair is that far, so the
// branch is predictable, where contact_normal's are a coin toss (issue 27: the collision was 17 % of a
// paper-original step, most of it in mispredicted branches).
bool out_of_reach(const Vec3& separation, const Vec3& change, double distance) {
  return separation.squaredNorm() >= 2.000001 * (distance * distance + change.squaredNorm());
}

}  // namespace

bool PairCollision::apply(Particles& particles, const NeighbourSearch& search, double dt, bool at_predicted) {
  const long n = static_cast<long>(particles.size());
  const PairRows neighbours = at_predicted ? search.candidates() : search.rows();
  change_.resize(n);  // each element written below, on the threads (no serial fill first)
  // The step takes each particle from r^n to r^n + dt u: from where it stands minus dt u at r*, from
  // where it stands at r^n. The pairs read (the Verlet list at r*, the pairs at r^n) hold every pair
  // closer than the search radius re where the particles stand, so every pair that can meet within
  // `distance` while each moves less than (re - distance)/2: a Courant number below 0.8 at re = 2.1 l0.
  const double ahead = at_predicted ? 0.0 : dt;
  const double factor = 0.5 * (1.0 + restitution_);
  const double shift = at_predicted ? dt : 0.0;
  fixed_partners_hit_.resize(n);
  for (auto& hit : fixed_partners_hit_) hit.clear();
  moved_.resize(n);
  hit_grew_.resize(n);
  // After the first pass only a particle that moved, or has a partner that did, can find a
  // different change; the others would find none again.
  const auto retested = [&](long i) {
    if (moved_[i]) return true;
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
      if (moved_[neighbours.neighbour(k)]) return true;
    }
    return false;
  };
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    for_each_particle(shares_, n, [&](long i) {
      if (!particles.is_fluid(i) || (pass > 0 && !retested(i))) {
        change_[i] = Vec3::Zero();
        hit_grew_[i] = 0;
        return;
      }
      const Vec3 end_i = particles.position[i] + ahead * particles.velocity[i];
      const Vec3 start_i = end_i - dt * particles.velocity[i];
      Vec3 du = wall_change(particles, neighbours, i, end_i);
      auto& hit = fixed_partners_hit_[i];
      const std::size_t hits_before = hit.size();
      for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
        const int j = neighbours.neighbour(k);
        if (!collides_with(particles.type[j])) continue;
        const bool fixed = !particles.is_fluid(j);
        if (fixed && std::find(hit.begin(), hit.end(), j) != hit.end()) continue;
        const Vec3 start_j = particles.position[j] + ahead * particles.velocity[j] - dt * particles.velocity[j];
        const Vec3 relative = particles.velocity[j] - particles.velocity[i];
        const Vec3 separation = start_j - start_i, change = dt * relative;
        if (out_of_reach(separation, change, distance_)) continue;
        Vec3 normal;
        if (!contact_normal(separation, change, distance_, normal)) continue;
        const double approach = relative.dot(normal);
        if (approach >= 0.0) continue;
        du += factor * approach * normal;
        if (fixed) hit.push_back(j);
      }
      change_[i] = du;
      hit_grew_[i] = hit.size() != hits_before;
    });
    long changed = 0;
#pragma omp parallel for schedule(static) reduction(+ : changed)
    for (long i = 0; i < n; ++i) {
      moved_[i] = !change_[i].isZero(0.0) || hit_grew_[i];
      if (!moved_[i]) continue;
      particles.velocity[i] += change_[i];
      particles.position[i] += shift * change_[i];
      ++changed;
    }
    if (changed == 0) return true;
  }
  return false;
}

void CollisionWallSurface::after_correction(Particles& particles, const NeighbourSearch& neighbours, double dt) {
  const long n = static_cast<long>(particles.size());
  // Each particle reads only its own position and the fixed walls': no pass of its own is needed.
  for_each_particle(wall_shares_, n, [&](long i) {
    if (!particles.is_fluid(i)) return;
    const Vec3 du = wall_change(particles, neighbours.rows(), i, particles.position[i]);
    particles.velocity[i] += du;
    particles.position[i] += dt * du;
  });
}

// The normal where i stands, its distance from the wall at xi.
Vec3 CollisionWallSurface::wall_change(const Particles& particles, const PairRows& neighbours, std::size_t i,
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
