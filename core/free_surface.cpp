#include "free_surface.hpp"

namespace mps {

void FreeSurfacePndBeta::flag(Particles& particles, double n0) const {
  const long n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    particles.free_surface[i] = particles.carries_pressure(i) && particles.number_density[i] < beta_ * n0;
  }
}

}  // namespace mps
