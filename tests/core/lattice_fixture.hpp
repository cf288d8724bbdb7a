// A block of fluid particles on a perfect lattice with its neighbour search:
// the setting in which the MPS operators are exact (linear and quadratic fields).
#pragma once
#include <cmath>

#include "kernels/kernel_koshizuka.hpp"
#include "kernels/reference_values.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"

struct LatticeBlock {
  mps::Particles particles;
  mps::NeighbourSearch neighbours;
  mps::KernelKoshizuka kernel;
  double l0 = 0.01;
  int cells = 0;

  LatticeBlock(int dimension, int cells_per_side, double re_over_l0) : cells(cells_per_side) {
    particles.dimension = dimension;
    const int nz = dimension == 3 ? cells : 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
          mps::Vec3 x((i + 0.5) * l0, (j + 0.5) * l0, dimension == 3 ? (k + 0.5) * l0 : 0.0);
          particles.add(x, mps::Vec3::Zero(), mps::ParticleType::fluid);
        }
    neighbours.configure(mps::Vec3::Zero(), mps::Vec3::Constant(cells * l0), re_over_l0 * l0, dimension);
    neighbours.build(particles.position, particles.type);
  }

  mps::OperatorScale scale(double re_over_l0) const {
    const auto sums = mps::lattice_sums(kernel, re_over_l0 * l0, l0, particles.dimension);
    return {re_over_l0 * l0, sums.n0, sums.lambda};
  }

  // Particles whose whole neighbourhood lies inside the block.
  bool interior(std::size_t i, double re_over_l0) const {
    const double margin = (std::ceil(re_over_l0) + 0.5) * l0;
    for (int a = 0; a < particles.dimension; ++a) {
      const double x = particles.position[i][a];
      if (x < margin || x > cells * l0 - margin) return false;
    }
    return true;
  }
};
