// Eq. 26, Khayyer & Gotoh (2009), higher-order source (HS), corrected form (EQUATIONS.md):
// <lap p>_i = -(rho/(n0 dt)) (Dn/Dt)*_i with (Dn/Dt)_i = sum_j w'(r_ij) (r_ij . u*_ij)/r_ij,
// evaluated at r* with the number density's radius. The time derivative of n replaces the
// deviation n* - n0, which removes the pressure noise of eq. 25. Approaching pairs
// (r_ij . u_ij < 0, w' < 0) raise the pressure.
// The source has no term that pulls n back to n0 and no relaxation (eq. 25 needs gamma = 0.2
// here): dt (Dn/Dt) is the whole step's change n* - n^n. On the lattice it also over-corrects
// div u: -sum_j w'(r_ij) r_ij / d is 1.42 n0 for kernel 3 at 2.1 l0 (1.30 n0 for kernel 6 at 3.1 l0),
// and kernel 3's w' = -re/r^2 lets the nearest pairs dominate it. Measured in the still tank
// (tests/integration, l0 = 0.02 m): kernel 3 at 2.1 l0 stops at t = 1.6 s (one particle at
// Courant 5) at dt = 1 ms and reads +3.75 % at dt = 0.5 ms; kernel 6 at 3.1 l0 stays within
// 1.1 % at dt = 0.5-1 ms, which the integration test uses.
#pragma once
#include "parallel/particle_shares.hpp"
#include "pressure/poisson_source.hpp"

namespace mps {

class PoissonSourcePndHighOrder final : public PoissonSource {
 public:
  void compute(const PressureContext& context, std::vector<double>& source) const override;

 private:
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  mutable ParticleShares shares_;
};

}  // namespace mps
