#include "turbulence/turbulence_k_epsilon.hpp"

#include <algorithm>

#include "parallel/loop_schedule.hpp"

namespace mps {

namespace {
// k and eps must stay positive (EQUATIONS.md eqs. 39-40); a floor, not physics.
constexpr double kFloor = 1e-12;
}  // namespace

TurbulenceKEpsilon::TurbulenceKEpsilon(double k0, double eps0, KEpsilonConstants constants)
    : k0_(k0), eps0_(eps0), c_(constants) {}

// Eq. 14 form of div(Gamma grad phi): (2d/(lambda n0)) sum_j Gamma_ij (phi_j - phi_i) w_ij.
void TurbulenceKEpsilon::diffuse(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                                 const OperatorScale& scale, const std::vector<double>& field, double sigma,
                                 std::vector<double>& out) const {
  const long n = static_cast<long>(particles.size());
  const double factor = 2.0 * particles.dimension / (scale.lambda * scale.n0);
  out.assign(n, 0.0);
  const PairWeights weight = neighbours.weights(kernel, scale.re);
#pragma omp parallel for schedule(runtime)
  for (long i = 0; i < n; ++i) {
    if (!particles.is_fluid(i)) continue;
    double sum = 0.0;
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
      const int j = neighbours.neighbour(k);
      if (!particles.is_fluid(j)) continue;  // no flux through walls
      const double gamma = (eddy_viscosity_[i] + eddy_viscosity_[j]) / (2.0 * sigma);
      sum += gamma * (field[j] - field[i]) * weight(particles.position, i, k);
    }
    out[i] = factor * sum;
  }
}

void TurbulenceKEpsilon::add_acceleration(const Particles& particles, const NeighbourSearch& neighbours,
                                          const Kernel& kernel, const ReferenceScales& scales, double dt,
                                          std::vector<Vec3>& acceleration) {
  const long n = static_cast<long>(particles.size());
  if (k_.size() != particles.size()) {
    k_.assign(n, k0_);
    eps_.assign(n, eps0_);
  }
  eddy_viscosity_.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) eddy_viscosity_[i] = c_.c_mu * k_[i] * k_[i] / eps_[i];  // eq. 38
  stress_.compute_strain(particles, neighbours, kernel, scales.gradient);
  stress_.add_divergence(particles, neighbours, kernel, scales.gradient, eddy_viscosity_, acceleration);
  diffuse(particles, neighbours, kernel, scales.laplacian, k_, c_.sigma_k, k_diffusion_);
  diffuse(particles, neighbours, kernel, scales.laplacian, eps_, c_.sigma_eps, eps_diffusion_);
  const auto& strain = stress_.strain();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (!particles.is_fluid(i)) continue;
    const double production = 2.0 * eddy_viscosity_[i] * strain[i].squaredNorm();  // eq. 41
    const double k = k_[i];
    const double eps = eps_[i];
    k_[i] = std::max(kFloor, k + dt * (production - eps + k_diffusion_[i]));                              // eq. 39
    eps_[i] = std::max(kFloor, eps + dt * ((eps / k) * (c_.c1 * production - c_.c2 * eps) + eps_diffusion_[i]));  // eq. 40
  }
}

}  // namespace mps
