#include "operators/pressure_gradient.hpp"

#include <Eigen/Dense>

namespace mps {

namespace {

// Below this determinant (1 on a full lattice; at 2.1 l0, kernel 3: 0.43 on a surface row, 0.18 at a
// square's corner, 0.04 at a cube's) the neighbourhood nearly spans fewer than d directions (a splash
// particle with one or two neighbours) and M_i cannot be inverted safely: the sum stays uncorrected.
constexpr double kSmallestMomentDeterminant = 0.01;

// M_i^{-1} sum, M_i = (d/n0) moment, in the particles' dimension (the unused axes keep 1).
Vec3 moment_corrected(Eigen::Matrix3d moment, const Vec3& sum, int dimension, double n0) {
  moment *= static_cast<double>(dimension) / n0;
  for (int a = dimension; a < 3; ++a) moment(a, a) = 1.0;
  if (moment.determinant() < kSmallestMomentDeterminant) return sum;
  return moment.inverse() * sum;
}

// Pmin_i and where it is: the least pressure over i and its pressure-carrying neighbours (eq. 16),
// i itself where no neighbour's is lower.
void local_minimum(const Particles& particles, const NeighbourSearch& neighbours, double re,
                   std::vector<double>& pmin, std::vector<int>& argmin, ParticleShares& shares) {
  const long n = static_cast<long>(particles.size());
  pmin.resize(n);
  argmin.resize(n);
  for_each_particle(shares, n, [&](long i) {
    double best = particles.pressure[i];
    int where = static_cast<int>(i);
    if (particles.carries_pressure(i)) {
      for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, re); ++k) {
        const int j = neighbours.neighbour(k);
        if (!particles.carries_pressure(j)) continue;
        // A tie among neighbours (the free surface's many p = 0) goes to the lowest id, whatever the
        // order of the pairs (which reordering changes: cell_order.hpp): eq. 18's partner term pushes
        // away from it.
        const double p_j = particles.pressure[j];
        const bool tie = p_j == best && where != static_cast<int>(i) && particles.id[j] < particles.id[where];
        if (p_j < best || tie) {
          best = p_j;
          where = j;
        }
      }
    }
    pmin[i] = best;
    argmin[i] = where;
  });
}

}  // namespace

template <typename Form>
void PairwisePressureGradient<Form>::accelerate(const Particles& particles, const NeighbourSearch& neighbours,
                                                const Kernel& kernel, const OperatorScale& scale, double density,
                                                std::vector<Vec3>& acceleration) const {
  static_assert(Form::kUsesMinimum || !Form::kAddsMinimumPartnerTerm, "the partner term needs Pmin");
  if constexpr (Form::kUsesMinimum) local_minimum(particles, neighbours, scale.re, pmin_, argmin_, minimum_shares_);
  const auto minimum = [&](long i) { return Form::kUsesMinimum ? pmin_[i] : 0.0; };
  const long n = static_cast<long>(particles.size());
  const double factor = -static_cast<double>(particles.dimension) / (scale.n0 * density);
  acceleration.resize(n);  // each element written below, on the threads (no serial fill first)
  const PairWeights weight = neighbours.weights(kernel, scale.re);
  for_each_particle(shares_, n, [&](long i) {
    if (!particles.is_fluid(i)) {
      acceleration[i] = Vec3::Zero();
      return;
    }
    const Vec3& xi = particles.position[i];
    const double p_i = particles.pressure[i];
    Vec3 sum = Vec3::Zero();
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
      const int j = neighbours.neighbour(k);
      if (!particles.carries_pressure(j)) continue;
      const Vec3 rij = particles.position[j] - xi;
      const double r = rij.norm();  // pair_distance
      const double f = Form::pair_pressure(p_i, particles.pressure[j], minimum(i), minimum(j));
      const double w = weight(particles.position, i, k);
      sum += f * w / (r * r) * rij;
      if constexpr (Form::kCorrectsWithMomentMatrix) moment += w / (r * r) * rij * rij.transpose();
    }
    if constexpr (Form::kCorrectsWithMomentMatrix) sum = moment_corrected(moment, sum, particles.dimension, scale.n0);
    if constexpr (Form::kAddsMinimumPartnerTerm) {
      const int m = argmin_[i];
      if (m != static_cast<int>(i)) {
        const Vec3 rim = particles.position[m] - xi;
        const double r = rim.norm();
        sum += (p_i - pmin_[i]) * kernel.weight(r, scale.re) / (r * r) * rim;
      }
    }
    acceleration[i] = factor * sum;
  });
}

template class PairwisePressureGradient<GradientStandard>;
template class PairwisePressureGradient<GradientStandardCorrected>;
template class PairwisePressureGradient<GradientPmin>;
template class PairwisePressureGradient<GradientRepulsiveSum>;
template class PairwisePressureGradient<GradientKhayyerGotoh>;
template class PairwisePressureGradient<GradientSanchezMondragon>;

}  // namespace mps
