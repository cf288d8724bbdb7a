#include "viscous_laplacian.hpp"

#include "loop_schedule.hpp"
#include "reference_values.hpp"

namespace mps {

void PairSumLaplacian::apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                             const OperatorScale& scale, std::vector<Vec3>& laplacian) const {
  const long n = static_cast<long>(particles.size());
  const int d = particles.dimension;
  laplacian.assign(n, Vec3::Zero());
#pragma omp parallel for schedule(dynamic, kNeighbourLoopChunk)
  for (long i = 0; i < n; ++i) {
    if (!particles.is_fluid(i)) continue;
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
      const int j = neighbours.neighbour(k);
      if (particles.type[j] == ParticleType::lost || !neighbours.within(particles.position, i, k, scale.re)) continue;
      sum += pair_weight_of(neighbours, particles.position, i, k, kernel, scale.re, d) *
             (particles.velocity[j] - particles.velocity[i]);
    }
    laplacian[i] = factor_ * sum;
  }
}

void LaplacianStandard::calibrate(const Kernel& kernel, double re, double l0, int dimension) {
  const LatticeSums sums = lattice_sums(kernel, re, l0, dimension);
  factor_ = 2.0 * dimension / (sums.lambda * sums.n0);  // eq. 14
}

double LaplacianStandard::pair_weight(const Kernel& kernel, double r, double re, int) const {
  return kernel.weight(r, re);
}

double LaplacianStandard::pair_weight_of(const NeighbourSearch& neighbours, const std::vector<Vec3>& position,
                                         std::size_t i, std::size_t k, const Kernel& kernel, double re, int) const {
  return neighbours.weight(position, i, k, kernel, re);
}

void LatticeCalibratedLaplacian::calibrate(const Kernel& kernel, double re, double l0, int dimension) {
  const double n0 = lattice_sums(kernel, re, l0, dimension).n0;
  // lap(x^2) at the origin: phi_ij = x_j^2 - 0.
  const double sum = lattice_sum(re, l0, dimension, [&](const Vec3& x, double r) {
    return x.x() * x.x() * pair_weight(kernel, r, re, dimension);
  });
  raw_lattice_value_ = prefactor(dimension) * sum / n0;
  factor_ = 2.0 / sum;  // the paper's prefactor/n0 times the calibration 2/raw
}

double LaplacianKhayyerGotoh::pair_weight(const Kernel& kernel, double r, double re, int dimension) const {
  return kernel.second_derivative(r, re) + (dimension - 3) * kernel.derivative(r, re) / r;  // eq. 20
}

double LaplacianXuJin::pair_weight(const Kernel& kernel, double r, double re, int dimension) const {
  return ((dimension + 2) * kernel.weight(r, re) + r * kernel.derivative(r, re)) / (r * r);  // eq. 21
}

}  // namespace mps
