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

// converged: the solve met its tolerance (an iterative solver) or factorised (a direct one). When it
// did not, failure says why and what to change, and relative_residual is that of the x it leaves
// (the first guess where no solve ran).
struct SolveStats {
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = true;
  const char* failure = "";
};

// The failure of an iterative solve that stopped at max_iterations above its tolerance.
inline constexpr const char* kIterationLimitReached =
    "it reached its iteration limit (raise solver.linear_solver.max_iterations, use a stronger "
    "solver.linear_solver.preconditioner, or a smaller time.dt)";

// |A x - b| / |b| (0 for b = 0).
inline double relative_residual(const LinearSystem& system, const Eigen::VectorXd& x) {
  const double norm_b = system.rhs.norm();
  return norm_b > 0.0 ? (system.matrix * x - system.rhs).norm() / norm_b : 0.0;
}

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual SolveStats solve(const LinearSystem& system, Eigen::VectorXd& x) = 0;
};

}  // namespace mps
