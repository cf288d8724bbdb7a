#include "pressure/poisson_source_highorder.hpp"

namespace mps {

void PoissonSourcePndHighOrder::compute(const PressureContext& context, std::vector<double>& source) const {
  const Particles& p = context.particles;
  const NeighbourSearch& nb = context.neighbours;
  const OperatorScale& scale = context.scales.number_density;
  const std::vector<Vec3>& u = context.velocity;
  const double factor = -context.density / (scale.n0 * context.dt);
  const long n = static_cast<long>(p.size());
  source.resize(n);  // each element written below, on the threads (no serial fill first)
  for_each_particle(shares_, n, [&](long i) {
    if (!p.carries_pressure(i)) {
      source[i] = 0.0;
      return;
    }
    double rate = 0.0;  // (Dn/Dt)_i
    for (std::size_t k = nb.begin(i); k < nb.end(i, scale.re); ++k) {
      const int j = nb.neighbour(k);
      if (p.type[j] == ParticleType::lost) continue;
      const Vec3 rij = p.position[j] - p.position[i];
      const double r = rij.norm();  // pair_distance
      if (r <= 0.0) continue;
      rate += context.kernel.derivative(r, scale.re) * rij.dot(u[j] - u[i]) / r;
    }
    source[i] = factor * rate;
  });
}

}  // namespace mps
