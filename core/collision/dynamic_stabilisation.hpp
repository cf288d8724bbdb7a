// Dynamic stabilisation (DS) of Tsuruta, Khayyer & Gotoh (2013, Computers & Fluids 82): a repulsion
// that is zero while every pair keeps its reference distance d (the still lattice: neighbours l0
// apart) and, for a pair closer than d, adds the velocity that restores that distance within one
// step (a fluid pair; a fluid particle against a fixed wall takes half of it). The plain pressure
// gradients (eq. 12 type) do not repel, and pairs close in.
#pragma once

#include "collision/collision_model.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

// After the pressure correction, at r^{n+1} (the DS term is part of the pressure gradient of the
// step's end): fluid particle i closer than d to partner j gains
//   du_i = -rho_j/(rho_i + rho_j) (d - |r_ij|)/dt r_ij/|r_ij|,   r_ij = r_j - r_i,
// the DS paper's share, 1/2 at equal densities for every partner: pairwise and antisymmetric between
// fluid particles (momentum conserved, the pair ends the step at d); a wall or dummy partner does not
// move, so a fluid particle closer than d to the wall closes half its gap to d in the step. One pass
// over the pairs at r^{n+1}, as in the DS paper (no iteration).
class DynamicStabilisation final : public CollisionModel {
 public:
  explicit DynamicStabilisation(double distance) : distance_(distance) {}
  // Before the pressure nothing is done: DS acts with the pressure gradient, where the step ends.
  bool apply(Particles&, const NeighbourSearch&, double, bool) override { return true; }
  void after_correction(Particles& particles, const NeighbourSearch& neighbours, double dt) override;

 private:
  double distance_;
  std::vector<Vec3> change_;
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  ParticleShares shares_;
};

}  // namespace mps
