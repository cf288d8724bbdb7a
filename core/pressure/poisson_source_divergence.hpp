// The divergence sources, evaluated at r^n with one neighbour search per step (review Fig. 2):
//   eq. 27, Tanaka & Masunaga (2010): S_i = (rho/dt) <div u*>_i - gamma (rho/dt^2)(n^k_i - n0)/n0
//   eq. 28, Lee et al. (2011):        S_i = (1 - gamma)(rho/dt) <div u*>_i - gamma (rho/dt^2)(n^k_i - n0)/n0
// (EQUATIONS.md: the printed rho/dt of the second term of eq. 28 is rho/dt^2). n^k is the
// number density at r^n, which the step computes on the same neighbour list as div u*
// (eq. 13) because these formulations do not move the particles to r*. The small gamma term
// keeps the density from drifting, which a pure divergence source lets accumulate.
#pragma once
#include "parallel/particle_shares.hpp"
#include "pressure/poisson_source.hpp"

namespace mps {

class PoissonSourceDivergence final : public PoissonSource {
 public:
  // divergence_weight: 1 for eq. 27, 1 - gamma for eq. 28.
  PoissonSourceDivergence(double divergence_weight, double gamma)
      : divergence_weight_(divergence_weight), density_term_(gamma) {}
  void compute(const PressureContext& context, std::vector<double>& source) const override;

 private:
  double divergence_weight_;
  PoissonSourcePnd density_term_;  // -gamma (rho/dt^2)(n^k - n0)/n0, the form of eq. 25
  mutable std::vector<double> divergence_;
  mutable ParticleShares shares_;  // of the divergence's loop (particle_shares.hpp)
};

}  // namespace mps
