// The lambda of the Poisson equation's Laplacian, per particle.
#pragma once
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

class LambdaModel {
 public:
  virtual ~LambdaModel() = default;
  // lambda_i for the particles that carry pressure; `velocity` is u* of the step.
  virtual void compute(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                       const OperatorScale& scale, double dt, const std::vector<Vec3>& velocity,
                       std::vector<double>& lambda) const = 0;
};

// Eq. 15: the lattice sum of the initial arrangement, the same for every particle.
class LambdaStandard final : public LambdaModel {
 public:
  void compute(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
               const OperatorScale& scale, double dt, const std::vector<Vec3>& velocity,
               std::vector<double>& lambda) const override;
};

// Eq. 30, Sanchez-Mondragon (2016): lambda*_i = lambda0 - dt^2 sum_j |u*_ij|^2 w_ij / sum_j w_ij,
// read with the relative velocity u*_ij = u*_j - u*_i (EQUATIONS.md), guarded to stay >= 10% of lambda0.
class LambdaCorrected final : public LambdaModel {
 public:
  void compute(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
               const OperatorScale& scale, double dt, const std::vector<Vec3>& velocity,
               std::vector<double>& lambda) const override;

 private:
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  mutable ParticleShares shares_;
};

}  // namespace mps
