// Particle collision models: a numerical safeguard against particles coming
// closer than a fraction of l0, where the kernel of eq. 3 is singular and the
// PND pressure explodes (EQUATIONS.md section B, PND step 3), and against
// particles crossing the wall.
#pragma once
#include <cstdint>
#include <vector>

#include "neighbours/neighbour_search.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

class CollisionModel {
 public:
  virtual ~CollisionModel() = default;
  // Adjusts the fluid velocities u* so that no pair comes closer than the model's distance on the
  // way from r^n to the predicted positions r* = r^n + dt u*. With `at_predicted` the particles
  // stand at r* (the PND step) and move by the velocity change times dt; otherwise they stand at r^n
  // (the divergence step, which keeps r^n for its pressure) and nothing moves. It reads the pairs
  // where the particles stand: at r* the Verlet list's (NeighbourSearch::candidates, after
  // update_verlet_list(): the pairs at r* are taken after the collision's moves), at r^n those of
  // the last build(). Returns false where the model gave up with pairs still closing in (the run counts
  // such steps, summary.json).
  virtual bool apply(Particles& particles, const NeighbourSearch& neighbours, double dt, bool at_predicted) = 0;
  // After the pressure correction, on u^{n+1} and r^{n+1} = r^n + dt u^{n+1}; `neighbours` is the
  // search the pressure used. A velocity change du moves the particle by dt du.
  virtual void after_correction(Particles&, const NeighbourSearch&, double) {}
};

// The pair collision of Koshizuka et al. (1998), as in [mps.c]: a fluid particle approaching a
// partner closer than `distance` loses (1 + e)/2 of their normal relative velocity (equal masses),
// e the restitution coefficient. Which particles are partners is the model's. Two departures from
// [mps.c], which tests each pair once, where the step ends:
// - A pair collides when it comes within `distance` at any time of the step (r^n to r^n + dt u),
//   along its normal where it first does. Tested where the step ends, a pair that passes through
//   the distance within the step is seen separating, or not at all: on the dam break at l0 =
//   0.012 m and dt = 1.4 ms (paper-original, with the passes below, step 1068) a plunging-jet particle and a surge particle
//   meeting at 4.7 m/s went from 0.62 l0 to 0.29 l0 in one step with almost no normal approach left at
//   the end, got 14 kPa from the number-density source and were thrown apart at 10 m/s.
// - A velocity change moves its particle by dt du (at r*), which can take it within `distance` of a
//   third particle that the pass saw apart (step 1051 of that run with the whole-step test and one pass: a jet particle stopped by the
//   surge was left 0.25 l0 under the next jet particle, which got 22 kPa and 24 m/s). The passes
//   repeat, each from the state the last left and on every particle at once (the result does not
//   depend on the thread count), until none changes a velocity, at most kMaxPasses (paper-divergence's
//   dam break at l0 0.012 m needed up to 13, most steps 1-8; a pass after the first tests only the
//   particles that moved or have a partner that did). A fixed partner (wall, dummy) leaves the particle approaching by design (the
//   equal-mass impulse of [mps.c]): it collides with a particle once a step, not again each pass.
class PairCollision : public CollisionModel {
 public:
  PairCollision(double distance, double restitution) : distance_(distance), restitution_(restitution) {}
  // False where kMaxPasses passes ended and the last still changed a velocity.
  bool apply(Particles& particles, const NeighbourSearch& neighbours, double dt, bool at_predicted) final;

 protected:
  virtual bool collides_with(ParticleType partner) const = 0;
  // The velocity change the wall gives fluid particle i tested at xi (where the step takes it).
  virtual Vec3 wall_change(const Particles&, const PairRows&, std::size_t, const Vec3&) const {
    return Vec3::Zero();
  }
  double restitution() const { return restitution_; }

 private:
  static constexpr int kMaxPasses = 16;
  double distance_;
  double restitution_;
  std::vector<Vec3> change_;
  std::vector<std::vector<int>> fixed_partners_hit_;  // per fluid particle, in this step
  std::vector<std::uint8_t> moved_;     // changed by the last pass
  std::vector<std::uint8_t> hit_grew_;  // a fixed partner added to its list in this pass
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  ParticleShares shares_;
};

// [mps.c]: every particle is a partner, wall and dummy particles as equal masses at rest, so a
// particle keeps (1 - e)/2 of its approach speed against a wall particle. The wall is then a row
// of discs l0 apart: a particle midway between two of them is l0/2 from both and never collides,
// and the normal of a pair tested where a step ends that took the particle between two wall
// particles lies along the wall (issue 3: how the dam break lost its particles; the full (1 + e)
// on each wall pair blew paper-original up at its first impact, Courant 100 at t = 0.62 s).
class CollisionKoshizuka final : public PairCollision {
 public:
  using PairCollision::PairCollision;

 protected:
  bool collides_with(ParticleType partner) const override { return partner != ParticleType::lost; }
};

// Fluid pairs as Koshizuka et al. (1998); the wall as one fixed, impermeable surface, l0/2 in front
// of its first layer of particles (`surface_offset`), which no particle centre crosses: a fluid
// particle beyond the surface and moving outwards has its normal velocity reversed and scaled by e
// (the full (1 + e) impulse of a wall that does not move). Tested twice: with the pairs, where the
// step would take the particle, so that the pressure is not computed with particles inside the wall
// (tested only at the end of the step, paper-wc's EOS pressure shot particles up the right wall of
// the coarse dam break at 30 m/s); and where the step ends (after_correction), since the pressure
// gradient can push a particle on through the surface.
// At fluid particle i the wall's inward normal points from the weighted centroid of i's wall and
// dummy neighbours to i, weight (1 - r/R)^2 to `normal_radius` R (the number density's re: the wall
// that n sees), so that it turns smoothly as i moves along a wall of discrete particles; i's distance
// from the first wall layer is measured from the nearest wall or dummy particle along that normal.
// On a flat wall the normal is exact midway between wall particles and above them; near a concave
// corner it leans between the two walls, the more the larger R (R = 4 l0, paper-original's search
// radius: 37 degrees near the dam break's floor-wall corner at l0 = 0.012 m, and a particle running
// into the corner was bounced onto its neighbour and out through the corner; R = 2.1 l0: none lost).
class CollisionWallSurface final : public PairCollision {
 public:
  CollisionWallSurface(double distance, double restitution, double surface_offset, double normal_radius)
      : PairCollision(distance, restitution), surface_offset_(surface_offset), normal_radius_(normal_radius) {}
  void after_correction(Particles& particles, const NeighbourSearch& neighbours, double dt) override;

 protected:
  bool collides_with(ParticleType partner) const override { return partner == ParticleType::fluid; }
  Vec3 wall_change(const Particles& particles, const PairRows& neighbours, std::size_t i,
                   const Vec3& xi) const override;

 private:
  double surface_offset_;
  double normal_radius_;
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  ParticleShares wall_shares_;
};

}  // namespace mps
