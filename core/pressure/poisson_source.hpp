// Source terms S_i of the pressure Poisson equation <lap p^{n+1}>_i = S_i (review eqs. 25-28).
#pragma once
#include <vector>

#include "pressure/pressure_formulation.hpp"

namespace mps {

class PoissonSource {
 public:
  virtual ~PoissonSource() = default;
  // source[i] for every particle that carries pressure.
  virtual void compute(const PressureContext& context, std::vector<double>& source) const = 0;
};

// Eq. 25, Koshizuka & Oka (1996): S_i = -gamma (rho/dt^2) (n*_i - n0)/n0; gamma = 1 is the
// review's form, gamma < 1 the relaxation of MPS-Basic.
class PoissonSourcePnd final : public PoissonSource {
 public:
  explicit PoissonSourcePnd(double relaxation) : relaxation_(relaxation) {}
  void compute(const PressureContext& context, std::vector<double>& source) const override;

 private:
  double relaxation_;
};

}  // namespace mps
