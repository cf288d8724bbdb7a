// Free-surface rules: which particles get the Dirichlet condition p = 0.
#pragma once
#include "model/particles.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

class FreeSurfaceRule {
 public:
  virtual ~FreeSurfaceRule() = default;
  // Sets particles.free_surface (fluid and wall particles) from particles.number_density,
  // computed at the number-density radius of `scale` with the pairs of `neighbours`.
  virtual void flag(Particles& particles, const NeighbourSearch& neighbours, const OperatorScale& scale) const = 0;
};

// Eq. 31, Koshizuka & Oka (1996): n*_i < beta n0 => surface.
class FreeSurfacePndBeta final : public FreeSurfaceRule {
 public:
  explicit FreeSurfacePndBeta(double beta) : beta_(beta) {}
  void flag(Particles& particles, const NeighbourSearch& neighbours, const OperatorScale& scale) const override;

 private:
  double beta_;
};

// Lee et al. (2011), with the neighbour count of Tanaka & Masunaga (2010) as the second test:
// n*_i < 0.80 n0 => surface; beta n0 > n*_i >= 0.80 n0 => surface only if N_i < 0.85 N0, where
// N_i counts the particles closer than re and N0 is that count on the initial lattice. A dip of
// n* below beta n0 inside the fluid (a gap or a stretched pair of the PND source's relaxed
// solution) keeps the particle's full neighbour count, so it is not taken for the surface.
class FreeSurfaceNeighbourCount final : public FreeSurfaceRule {
 public:
  FreeSurfaceNeighbourCount(double beta, double re_over_l0, int dimension);
  void flag(Particles& particles, const NeighbourSearch& neighbours, const OperatorScale& scale) const override;

 private:
  double beta_;
  double lattice_count_;  // N0
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  mutable ParticleShares shares_;
};

}  // namespace mps
