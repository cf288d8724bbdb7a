// Eqs. 38-41, standard k-epsilon (Launder & Spalding 1974, in MPS after Kolahdoozan et al.
// 2014): nu_t = C_mu k^2/eps; each particle carries k and eps, advanced explicitly by
//   dk/dt   = P_k - eps + div((nu + nu_t/sigma_k) grad k)
//   deps/dt = (eps/k)(C1 P_k - C2 eps) + div((nu + nu_t/sigma_eps) grad eps)
// with P_k = 2 nu_t S_ab S_ab (eq. 41) and the diffusion as the eq. 14 sum with
// Gamma_ij = (nu_t,i + nu_t,j)/(2 sigma) (EQUATIONS.md, the usual choice; molecular nu neglected).
#pragma once
#include "model/carried_fields.hpp"
#include "turbulence/eddy_viscosity_stress.hpp"
#include "turbulence/turbulence_model.hpp"

namespace mps {

struct KEpsilonConstants {  // the review's values (eqs. 38-40)
  double c_mu = 0.09;
  double sigma_k = 1.0;
  double sigma_eps = 1.3;
  double c1 = 1.44;
  double c2 = 1.92;
};

class TurbulenceKEpsilon final : public TurbulenceModel, public CarriesFields {
 public:
  // Every particle starts at (k0, eps0). Strain uses the gradient scale, diffusion the Laplacian's (eq. 14).
  TurbulenceKEpsilon(double k0, double eps0, KEpsilonConstants constants = {});
  void add_acceleration(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                        const ReferenceScales& scales, double dt, std::vector<Vec3>& acceleration) override;
  const std::vector<double>& k() const { return k_; }
  const std::vector<double>& epsilon() const { return eps_; }
  // k and eps are transported from step to step: checkpoints carry them (carried_fields.hpp).
  std::vector<std::vector<double>> carried_fields() const override { return {k_, eps_}; }
  void restore_carried_fields(std::vector<std::vector<double>> fields) override {
    k_ = std::move(fields.at(0));
    eps_ = std::move(fields.at(1));
  }

 private:
  void diffuse(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
               const OperatorScale& scale, const std::vector<double>& field, double sigma,
               std::vector<double>& out) const;

  double k0_, eps0_;
  KEpsilonConstants c_;
  EddyViscosityStress stress_;
  std::vector<double> k_, eps_, eddy_viscosity_, k_diffusion_, eps_diffusion_;
};

}  // namespace mps
