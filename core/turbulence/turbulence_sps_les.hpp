// Eqs. 35-37, sub-particle-scale LES (Gotoh et al. 2001): Smagorinsky eddy viscosity
// nu_t = (Cs Delta)^2 |S| with Cs = 0.15 (the review's value) and Delta = l0.
#pragma once
#include "turbulence/eddy_viscosity_stress.hpp"
#include "turbulence/turbulence_model.hpp"

namespace mps {

class TurbulenceSpsLes final : public TurbulenceModel {
 public:
  static constexpr double kSmagorinsky = 0.15;  // Cs of the review
  explicit TurbulenceSpsLes(double filter_width, double smagorinsky = kSmagorinsky)
      : length_(smagorinsky * filter_width) {}
  void add_acceleration(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                        const ReferenceScales& scales, double dt, std::vector<Vec3>& acceleration) override;
  // nu_t of every particle from the strain of the last add_acceleration (or compute_eddy_viscosity).
  void compute_eddy_viscosity(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                              const OperatorScale& scale);
  const std::vector<double>& eddy_viscosity() const { return eddy_viscosity_; }

 private:
  double length_;  // Cs Delta [m]
  EddyViscosityStress stress_;
  std::vector<double> eddy_viscosity_;
};

}  // namespace mps
