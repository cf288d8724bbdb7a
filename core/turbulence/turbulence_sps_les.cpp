#include "turbulence/turbulence_sps_les.hpp"

namespace mps {

void TurbulenceSpsLes::compute_eddy_viscosity(const Particles& particles, const NeighbourSearch& neighbours,
                                              const Kernel& kernel, const OperatorScale& scale) {
  stress_.compute_strain(particles, neighbours, kernel, scale);
  const auto& strain = stress_.strain();
  const long n = static_cast<long>(strain.size());
  eddy_viscosity_.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    eddy_viscosity_[i] = length_ * length_ * EddyViscosityStress::magnitude(strain[i]);  // eq. 37
  }
}

void TurbulenceSpsLes::add_acceleration(const Particles& particles, const NeighbourSearch& neighbours,
                                        const Kernel& kernel, const ReferenceScales& scales, double,
                                        std::vector<Vec3>& acceleration) {
  compute_eddy_viscosity(particles, neighbours, kernel, scales.gradient);
  stress_.add_divergence(particles, neighbours, kernel, scales.gradient, eddy_viscosity_, acceleration);
}

}  // namespace mps
