// Solvers of the pressure equation's symmetric positive definite system A p = b.
// x comes in as the first guess (the last step's pressure when warm-started).
#pragma once
#include <Eigen/Sparse>
#include <string>

namespace mps {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct SolveStats {
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = true;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual SolveStats solve(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
};

}  // namespace mps
