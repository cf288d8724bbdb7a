#include "reference_values.hpp"

#include <cmath>

namespace mps {

LatticeSums lattice_sums(const Kernel& kernel, double re, double l0, int dimension) {
  // Reach ceil(re/l0) + 1 cells so that no lattice point inside re is missed.
  const int reach = static_cast<int>(std::ceil(re / l0)) + 1;
  const int reach_z = dimension == 3 ? reach : 0;
  double sum_w = 0.0;
  double sum_r2w = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      for (int k = -reach_z; k <= reach_z; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double r2 = l0 * l0 * static_cast<double>(i * i + j * j + k * k);
        const double r = std::sqrt(r2);
        if (r >= re) continue;
        const double w = kernel.weight(r, re);
        sum_w += w;
        sum_r2w += r2 * w;
      }
    }
  }
  LatticeSums sums;
  sums.n0 = sum_w;
  sums.lambda = sum_w > 0.0 ? sum_r2w / sum_w : 0.0;
  return sums;
}

}  // namespace mps
