// Free-surface rules: which particles get the Dirichlet condition p = 0.
#pragma once
#include "particles.hpp"

namespace mps {

class FreeSurfaceRule {
 public:
  virtual ~FreeSurfaceRule() = default;
  // Sets particles.free_surface from particles.number_density (fluid and wall particles).
  virtual void flag(Particles& particles, double n0) const = 0;
};

// Eq. 31, Koshizuka & Oka (1996): n*_i < beta n0 => surface.
class FreeSurfacePndBeta final : public FreeSurfaceRule {
 public:
  explicit FreeSurfacePndBeta(double beta) : beta_(beta) {}
  void flag(Particles& particles, double n0) const override;

 private:
  double beta_;
};

}  // namespace mps
