// A coarse system like the two-level preconditioner's (coarse_solver_by_domains.hpp): a grid of
// nx x ny x nz points of spacing 1 with 9-point (3D: 27-point) couplings.
#pragma once
#include <Eigen/Sparse>
#include <vector>

#include "model/particles.hpp"

struct GridSystem {
  Eigen::SparseMatrix<double> matrix;
  std::vector<mps::Vec3> point;
};

// -1 to each of the (up to) 3^d - 1 neighbours, the diagonal their count plus `shift` (the
// Dirichlet rows' positive shift): symmetric, positive definite for shift > 0.
inline GridSystem grid(int nx, int ny, int nz, double shift) {
  GridSystem g;
  const auto index = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  std::vector<Eigen::Triplet<double>> entries;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        g.point.emplace_back(i, j, k);
        int neighbours = 0;
        for (int dk = -1; dk <= 1; ++dk) {
          for (int dj = -1; dj <= 1; ++dj) {
            for (int di = -1; di <= 1; ++di) {
              const int a = i + di, b = j + dj, c = k + dk;
              if ((di == 0 && dj == 0 && dk == 0) || a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
              entries.emplace_back(index(i, j, k), index(a, b, c), -1.0);
              ++neighbours;
            }
          }
        }
        entries.emplace_back(index(i, j, k), index(i, j, k), neighbours + shift);
      }
    }
  }
  const int n = nx * ny * nz;
  g.matrix.resize(n, n);
  g.matrix.setFromTriplets(entries.begin(), entries.end());
  return g;
}
