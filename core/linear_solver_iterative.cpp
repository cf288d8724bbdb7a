#include "linear_solver_iterative.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace mps {

namespace {
template <typename Solver>
SolveStats run_iterative(Solver& solver, const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         double tolerance, int max_iterations) {
  solver.setTolerance(tolerance);
  solver.setMaxIterations(max_iterations);
  solver.compute(a);
  x = solver.solveWithGuess(b, x);
  SolveStats stats;
  stats.iterations = static_cast<int>(solver.iterations());
  stats.relative_residual = solver.error();
  stats.converged = solver.info() == Eigen::Success;
  return stats;
}
}  // namespace

LinearSolverConjugateGradient::LinearSolverConjugateGradient(double tolerance, int max_iterations,
                                                             Preconditioner preconditioner)
    : tolerance_(tolerance), max_iterations_(max_iterations), preconditioner_(preconditioner) {}

SolveStats LinearSolverConjugateGradient::solve(const SparseMatrix& a, const Eigen::VectorXd& b,
                                                Eigen::VectorXd& x) {
  // Lower|Upper on a row-major matrix lets Eigen run the product with OpenMP.
  if (preconditioner_ == Preconditioner::incomplete_cholesky) {
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                             Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>
        solver;
    return run_iterative(solver, a, b, x, tolerance_, max_iterations_);
  }
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>>
      solver;
  return run_iterative(solver, a, b, x, tolerance_, max_iterations_);
}

LinearSolverBiCgStab::LinearSolverBiCgStab(double tolerance, int max_iterations)
    : tolerance_(tolerance), max_iterations_(max_iterations) {}

SolveStats LinearSolverBiCgStab::solve(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>> solver;
  return run_iterative(solver, a, b, x, tolerance_, max_iterations_);
}

}  // namespace mps
