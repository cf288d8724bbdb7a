#include "linear_solvers/linear_solver_cholmod.hpp"

#include <Eigen/CholmodSupport>

namespace mps {

SolveStats LinearSolverCholmod::solve(const LinearSystem& system, Eigen::VectorXd& x) {
  const Eigen::VectorXd& b = system.rhs;
  const Eigen::SparseMatrix<double> column_major = system.matrix;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
  solver.cholmod().print = 0;  // a failure is reported once, by the step (SolveStats::failure), not also here
  solver.compute(column_major);
  SolveStats stats;
  if (solver.info() != Eigen::Success) {
    // No solution: x stays the first guess (the last step's pressure), which is no result.
    stats.converged = false;
    stats.relative_residual = relative_residual(system, x);
    stats.failure =
        "the CHOLMOD factorisation failed: the matrix is not positive definite (a fluid region with "
        "neither a free surface nor compressibility has no unique pressure; check the scene and solver.compressibility)";
    return stats;
  }
  x = solver.solve(b);
  stats.iterations = 1;
  stats.relative_residual = relative_residual(system, x);
  if (solver.info() != Eigen::Success) {
    stats.converged = false;
    stats.failure = "the CHOLMOD solve with its factorisation failed";
  }
  return stats;
}

}  // namespace mps
