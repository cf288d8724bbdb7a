// Solvers of the pressure equation's symmetric positive definite system A p = b.
// x comes in as the first guess (the last step's pressure when warm-started).
#pragma once
#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "model/particles.hpp"

namespace mps {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// A p = b, and where the particle of each unknown lies (a solver may group unknowns by place).
struct LinearSystem {
  const SparseMatrix& matrix;
  const Eigen::VectorXd& rhs;
  // Where the unknowns sit, for solvers that group them by place: row r is the particle at
  // position[particle_of_row[r]].
  const std::vector<Vec3>& position;
  const std::vector<int>& particle_of_row;
};

struct SolveStats {
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = true;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual SolveStats solve(const LinearSystem& system, Eigen::VectorXd& x) = 0;
};

}  // namespace mps
