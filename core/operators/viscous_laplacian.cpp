#include "operators/viscous_laplacian.hpp"

#include "kernels/reference_values.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

template <typename WeightOf>
void PairSumLaplacian::sum_pairs(const Particles& particles, const NeighbourSearch& neighbours,
                                 const OperatorScale& scale, WeightOf weight_of, std::vector<Vec3>& laplacian) const {
  const long n = static_cast<long>(particles.size());
  laplacian.resize(n);  // each element written below, on the threads (no serial fill first)
  for_each_particle(shares_, n, [&](long i) {
    if (!particles.is_fluid(i)) {
      laplacian[i] = Vec3::Zero();
      return;
    }
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
      const int j = neighbours.neighbour(k);
      if (particles.type[j] == ParticleType::lost) continue;
      sum += weight_of(i, k) * (particles.velocity[j] - particles.velocity[i]);
    }
    laplacian[i] = factor_ * sum;
  });
}

void LatticeCalibratedLaplacian::apply(const Particles& particles, const NeighbourSearch& neighbours,
                                       const Kernel& kernel, const OperatorScale& scale,
                                       std::vector<Vec3>& laplacian) const {
  const int d = particles.dimension;
  sum_pairs(particles, neighbours, scale, [&](std::size_t i, std::size_t k) {
    return pair_weight(kernel, pair_distance(particles.position, i, neighbours.neighbour(k)), scale.re, d);
  }, laplacian);
}

void LaplacianStandard::apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                              const OperatorScale& scale, std::vector<Vec3>& laplacian) const {
  const PairWeights weight = neighbours.weights(kernel, scale.re);
  sum_pairs(particles, neighbours, scale, [&](std::size_t i, std::size_t k) { return weight(particles.position, i, k); },
            laplacian);
}

void LaplacianStandard::calibrate(const Kernel& kernel, double re, double l0, int dimension) {
  const LatticeSums sums = lattice_sums(kernel, re, l0, dimension);
  factor_ = 2.0 * dimension / (sums.lambda * sums.n0);  // eq. 14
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
