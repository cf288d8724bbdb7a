// Particle collision models: a numerical safeguard against particles coming
// closer than a fraction of l0, where the kernel of eq. 3 is singular and the
// PND pressure explodes (EQUATIONS.md section B, PND step 3).
#pragma once
#include <vector>

#include "neighbour_search.hpp"

namespace mps {

class CollisionModel {
 public:
  virtual ~CollisionModel() = default;
  // Adjusts the fluid velocities (and positions, by the velocity change times dt).
  virtual void apply(Particles& particles, const NeighbourSearch& neighbours, double dt) = 0;
};

// Koshizuka et al. (1998), as in [mps.c]: a fluid particle approaching any particle
// closer than `distance` loses (1 + e)/2 of their normal relative velocity (equal masses,
// fixed walls at rest), e the restitution coefficient.
class CollisionKoshizuka final : public CollisionModel {
 public:
  CollisionKoshizuka(double distance, double restitution) : distance_(distance), restitution_(restitution) {}
  void apply(Particles& particles, const NeighbourSearch& neighbours, double dt) override;

 private:
  double distance_;
  double restitution_;
  std::vector<Vec3> change_;
};

}  // namespace mps
