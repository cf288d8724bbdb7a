// n0 (eq. 10) and lambda (eq. 15) of a kernel as lattice sums: particle i at the
// origin of a full square (2D) or cubic (3D) lattice of spacing l0. MPS uses the
// lattice sums, not the integrals: at small re/l0 the two differ strongly.
#pragma once
#include <functional>

#include "kernels/kernel.hpp"
#include "model/particles.hpp"

namespace mps {

struct LatticeSums {
  double n0 = 0.0;      // sum_j w(r_ij)                      [-]
  double lambda = 0.0;  // sum_j r_ij^2 w(r_ij) / sum_j w(r_ij) [m^2]
};

LatticeSums lattice_sums(const Kernel& kernel, double re, double l0, int dimension);

// sum over the lattice points x_j != 0 with |x_j| < re of term(x_j, |x_j|): the one lattice
// enumeration behind n0, lambda and the calibration of the Laplacians of eqs. 20-21.
double lattice_sum(double re, double l0, int dimension, const std::function<double(const Vec3&, double)>& term);

}  // namespace mps
