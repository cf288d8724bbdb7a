#include "operators/velocity_operators.hpp"

#include "operators/pair_gradient_sum.hpp"

namespace mps {

void velocity_divergence(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                         const OperatorScale& scale, const std::vector<Vec3>& velocity,
                         std::vector<double>& divergence, ParticleShares& shares) {
  pair_gradient_sum(
      particles, neighbours, kernel, scale, [&](long i) { return particles.carries_pressure(i); },
      [&](long i, int j, const Vec3& rij) { return (velocity[j] - velocity[i]).dot(rij); }, divergence, shares);
}

void velocity_gradient(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                       const OperatorScale& scale, const std::vector<Vec3>& velocity,
                       std::vector<Mat3>& gradient, ParticleShares& shares) {
  pair_gradient_sum(
      particles, neighbours, kernel, scale, [&](long i) { return particles.is_fluid(i); },
      [&](long i, int j, const Vec3& rij) -> Mat3 { return (velocity[j] - velocity[i]) * rij.transpose(); },
      gradient, shares);
}

void tensor_divergence(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                       const OperatorScale& scale, const std::vector<Mat3>& tensor, std::vector<Vec3>& divergence,
                       ParticleShares& shares) {
  pair_gradient_sum(
      particles, neighbours, kernel, scale, [&](long i) { return particles.is_fluid(i); },
      [&](long i, int j, const Vec3& rij) -> Vec3 {
        return particles.is_fluid(j) ? Vec3((tensor[j] - tensor[i]) * rij) : Vec3::Zero();
      },
      divergence, shares);
}

}  // namespace mps
