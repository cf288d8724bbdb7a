#include "operators/lambda_model.hpp"

#include <algorithm>

namespace mps {

void LambdaStandard::compute(const Particles& particles, const NeighbourSearch&, const Kernel&,
                             const OperatorScale& scale, double, const std::vector<Vec3>&,
                             std::vector<double>& lambda) const {
  lambda.assign(particles.size(), scale.lambda);
}

void LambdaCorrected::compute(const Particles& particles, const NeighbourSearch& neighbours,
                              const Kernel& kernel, const OperatorScale& scale, double dt,
                              const std::vector<Vec3>& velocity, std::vector<double>& lambda) const {
  // A guard, not physics: lambda* must stay positive for the matrix to stay definite.
  constexpr double kSmallestFraction = 0.1;
  const long n = static_cast<long>(particles.size());
  lambda.resize(n);  // each element written below, on the threads (no serial fill first)
  const PairWeights weight = neighbours.weights(kernel, scale.re);
  for_each_particle(shares_, n, [&](long i) {
    lambda[i] = scale.lambda;
    if (!particles.carries_pressure(i)) return;
    double sum_w = 0.0;
    double sum_u2w = 0.0;
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i, scale.re); ++k) {
      const int j = neighbours.neighbour(k);
      if (particles.type[j] == ParticleType::lost) continue;
      const double w = weight(particles.position, i, k);
      sum_w += w;
      sum_u2w += (velocity[j] - velocity[i]).squaredNorm() * w;
    }
    if (sum_w > 0.0) {
      lambda[i] = std::max(kSmallestFraction * scale.lambda, scale.lambda - dt * dt * sum_u2w / sum_w);
    }
  });
}

}  // namespace mps
