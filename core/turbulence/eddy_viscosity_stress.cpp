#include "turbulence/eddy_viscosity_stress.hpp"

#include <cmath>

namespace mps {

void EddyViscosityStress::compute_strain(const Particles& particles, const NeighbourSearch& neighbours,
                                         const Kernel& kernel, const OperatorScale& scale) {
  velocity_gradient(particles, neighbours, kernel, scale, particles.velocity, gradient_, gradient_shares_);
  strain_.resize(gradient_.size());
  const long n = static_cast<long>(gradient_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) strain_[i] = 0.5 * (gradient_[i] + gradient_[i].transpose());  // eq. 36
}

void EddyViscosityStress::add_divergence(const Particles& particles, const NeighbourSearch& neighbours,
                                         const Kernel& kernel, const OperatorScale& scale,
                                         const std::vector<double>& eddy_viscosity,
                                         std::vector<Vec3>& acceleration) {
  const long n = static_cast<long>(strain_.size());
  stress_.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) stress_[i] = 2.0 * eddy_viscosity[i] * strain_[i];  // eq. 35, tau/rho
  tensor_divergence(particles, neighbours, kernel, scale, stress_, divergence_, divergence_shares_);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) acceleration[i] += divergence_[i];
}

}  // namespace mps
