// Eq. 26, Khayyer & Gotoh (2009), higher-order source (HS), corrected form (EQUATIONS.md):
// <lap p>_i = -(rho/(n0 dt)) (Dn/Dt)*_i with (Dn/Dt)_i = sum_j w'(r_ij) (r_ij . u*_ij)/r_ij,
// evaluated at r* with the number density's radius. The time derivative of n replaces the
// deviation n* - n0, which removes the pressure noise of eq. 25. Approaching pairs
// (r_ij . u_ij < 0, w' < 0) raise the pressure.
#pragma once
#include "poisson_source.hpp"

namespace mps {

class PoissonSourcePndHighOrder final : public PoissonSource {
 public:
  void compute(const PressureContext& context, std::vector<double>& source) const override;
};

}  // namespace mps
