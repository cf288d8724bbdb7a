#include "operators/viscous_laplacian.hpp"

#include <omp.h>

#include "kernels/reference_values.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

template <typename RowWeights, typename ListWeights>
void PairSumLaplacian::sum_pairs(const Particles& particles, const NeighbourSearch& neighbours,
                                 const OperatorScale& scale, PairSource source, RowWeights row_weights,
                                 ListWeights list_weights, std::vector<Vec3>& laplacian) const {
  const long n = static_cast<long>(particles.size());
  laplacian.resize(n);  // each element written below, on the threads (no serial fill first)
  scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for_each_particle(shares_, n, [&](long i) {
    if (!particles.is_fluid(i)) {
      laplacian[i] = Vec3::Zero();
      return;
    }
    Vec3 sum = Vec3::Zero();
    const Vec3& ui = particles.velocity[i];
    if (source == PairSource::rows) {
      for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
        const int j = neighbours.neighbour(k);
        if (particles.type[j] != ParticleType::lost) sum += row_weights(i, k) * (particles.velocity[j] - ui);
      }
    } else {
      auto& [index, distance] = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
      const std::size_t room = neighbours.verlet_row_size(i);
      if (index.size() < room) {
        index.resize(2 * room);
        distance.resize(2 * room);
      }
      const std::size_t count =
          neighbours.pairs_within(particles.position, particles.type, i, scale.re, index.data(), distance.data());
      list_weights(distance.data(), count, distance.data());
      for (std::size_t a = 0; a < count; ++a) sum += distance[a] * (particles.velocity[index[a]] - ui);
    }
    laplacian[i] = factor_ * sum;
  });
}

void LatticeCalibratedLaplacian::apply(const Particles& particles, const NeighbourSearch& neighbours,
                                       const Kernel& kernel, const OperatorScale& scale, PairSource source,
                                       std::vector<Vec3>& laplacian) const {
  const int d = particles.dimension;
  sum_pairs(
      particles, neighbours, scale, source,
      [&](std::size_t i, std::size_t k) {
        return pair_weight(kernel, pair_distance(particles.position, i, neighbours.neighbour(k)), scale.re, d);
      },
      [&](const double* r, std::size_t count, double* g) {
        for (std::size_t a = 0; a < count; ++a) g[a] = pair_weight(kernel, r[a], scale.re, d);
      },
      laplacian);
}

void LaplacianStandard::apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                              const OperatorScale& scale, PairSource source, std::vector<Vec3>& laplacian) const {
  const PairWeights weight = neighbours.weights(kernel, scale.re);
  sum_pairs(
      particles, neighbours, scale, source, [&](std::size_t i, std::size_t k) { return weight(particles.position, i, k); },
      [&](const double* r, std::size_t count, double* w) { kernel.weights(r, count, scale.re, w); }, laplacian);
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
