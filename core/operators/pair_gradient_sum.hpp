// The MPS gradient pair sum (d/n0) sum_j term(j) w_ij / r^2 of eqs. 12, 13 and 36, over the
// neighbours within the operator's radius that are not lost. term(j, r_ij) carries the
// difference (f_j - f_i) combined with r_ij: a dot product gives the divergence (eq. 13), an
// outer product the velocity gradient (eq. 36), a tensor times r_ij a row-wise divergence.
#pragma once
#include <type_traits>
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

// 0 as a double or as an Eigen fixed-size vector or matrix: the sum's start.
template <typename Result>
Result zero_sum() {
  if constexpr (std::is_arithmetic_v<Result>) {
    return Result(0);
  } else {
    return Result::Zero();
  }
}

// `shares`: the calling loop's (particle_shares.hpp).
template <typename Result, typename Term, typename Includes>
void pair_gradient_sum(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                       const OperatorScale& scale, Includes includes_particle, Term term,
                       std::vector<Result>& out, ParticleShares& shares) {
  const long n = static_cast<long>(particles.size());
  const double factor = static_cast<double>(particles.dimension) / scale.n0;
  out.resize(n);
  const PairWeights weight = neighbours.weights(kernel, scale.re);
  for_each_particle(shares, n, [&](long i) {
    Result sum = zero_sum<Result>();
    if (includes_particle(i)) {
      for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
        const int j = neighbours.neighbour(k);
        if (particles.type[j] == ParticleType::lost) continue;
        const Vec3 rij = particles.position[j] - particles.position[i];
        const double r = rij.norm();  // pair_distance
        if (r <= 0.0) continue;
        sum += (weight(particles.position, i, k) / (r * r)) * term(i, j, rij);
      }
    }
    out[i] = factor * sum;
  });
}

}  // namespace mps
