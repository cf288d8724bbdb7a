// What every eddy-viscosity closure shares: the strain rate S (eq. 36) from the MPS velocity
// gradient, and the acceleration (1/rho) div tau with tau/rho = 2 nu_t S (eq. 35; the
// isotropic (2/3) k part is absorbed into the pressure, EQUATIONS.md), taken row-wise with
// the MPS divergence (EQUATIONS.md form (a)).
#pragma once
#include <vector>

#include "operators/velocity_operators.hpp"

namespace mps {

class EddyViscosityStress {
 public:
  // strain()[i] = S_i = (grad u + grad u^T)/2 for the fluid particles, zero elsewhere.
  void compute_strain(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                      const OperatorScale& scale);
  const std::vector<Mat3>& strain() const { return strain_; }
  // |S| = (2 S_ab S_ab)^(1/2) (eq. 37; in 2D the third row and column are zero).
  static double magnitude(const Mat3& s) { return std::sqrt(2.0 * s.squaredNorm()); }
  // acceleration_i += div(2 nu_t S)_i.
  void add_divergence(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                      const OperatorScale& scale, const std::vector<double>& eddy_viscosity,
                      std::vector<Vec3>& acceleration);

 private:
  std::vector<Mat3> gradient_;
  std::vector<Mat3> strain_;
  std::vector<Mat3> stress_;
  std::vector<Vec3> divergence_;
  ParticleShares gradient_shares_, divergence_shares_;  // of the two operators' loops (particle_shares.hpp)
};

}  // namespace mps
