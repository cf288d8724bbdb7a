#include "kernels/reference_values.hpp"

#include <cmath>

namespace mps {

double lattice_sum(double re, double l0, int dimension, const std::function<double(const Vec3&, double)>& term) {
  // Reach ceil(re/l0) + 1 cells so that no lattice point inside re is missed.
  const int reach = static_cast<int>(std::ceil(re / l0)) + 1;
  const int reach_z = dimension == 3 ? reach : 0;
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      for (int k = -reach_z; k <= reach_z; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const Vec3 x = l0 * Vec3(i, j, k);
        const double r = x.norm();
        if (r < re) sum += term(x, r);
      }
    }
  }
  return sum;
}

LatticeSums lattice_sums(const Kernel& kernel, double re, double l0, int dimension) {
  const double sum_w = lattice_sum(re, l0, dimension, [&](const Vec3&, double r) { return kernel.weight(r, re); });
  const double sum_r2w =
      lattice_sum(re, l0, dimension, [&](const Vec3&, double r) { return r * r * kernel.weight(r, re); });
  LatticeSums sums;
  sums.n0 = sum_w;
  sums.lambda = sum_w > 0.0 ? sum_r2w / sum_w : 0.0;
  return sums;
}

}  // namespace mps
