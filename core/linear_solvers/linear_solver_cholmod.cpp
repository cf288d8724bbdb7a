#include "linear_solvers/linear_solver_cholmod.hpp"

#include <Eigen/CholmodSupport>

namespace mps {

SolveStats LinearSolverCholmod::solve(const LinearSystem& system, Eigen::VectorXd& x) {
  const SparseMatrix& a = system.matrix;
  const Eigen::VectorXd& b = system.rhs;
  const Eigen::SparseMatrix<double> column_major = a;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
  solver.compute(column_major);
  SolveStats stats;
  if (solver.info() != Eigen::Success) {
    stats.converged = false;
    return stats;
  }
  x = solver.solve(b);
  stats.iterations = 1;
  const double norm_b = b.norm();
  stats.relative_residual = norm_b > 0.0 ? (a * x - b).norm() / norm_b : 0.0;
  stats.converged = solver.info() == Eigen::Success;
  return stats;
}

}  // namespace mps
