#include "linear_solvers/linear_solver_iterative.hpp"

#include <Eigen/IterativeLinearSolvers>

#include "linear_solvers/conjugate_gradient_team.hpp"
#include "linear_solvers/preconditioner_two_level_aggregation.hpp"

namespace mps {

namespace {
// A preconditioner that could not be set up (e.g. a zero pivot): no solve, x stays the first guess.
SolveStats failed_setup(const LinearSystem& system, const Eigen::VectorXd& x) {
  SolveStats stats;
  stats.relative_residual = relative_residual(system, x);
  stats.converged = false;
  stats.failure = "its preconditioner could not be set up (a zero or negative pivot: try another "
                  "solver.linear_solver.preconditioner)";
  return stats;
}

template <typename Solver>
SolveStats run_iterative(Solver& solver, const LinearSystem& system, Eigen::VectorXd& x, double tolerance,
                         int max_iterations) {
  solver.setTolerance(tolerance);
  solver.setMaxIterations(max_iterations);
  solver.compute(system.matrix);
  if (solver.preconditioner().info() != Eigen::Success) return failed_setup(system, x);
  SolveStats stats;
  x = solver.solveWithGuess(system.rhs, x);
  stats.iterations = static_cast<int>(solver.iterations());
  stats.relative_residual = solver.error();
  stats.converged = solver.info() == Eigen::Success;
  if (!stats.converged) stats.failure = kIterationLimitReached;
  return stats;
}

// Lower|Upper on a row-major matrix lets Eigen run the product with OpenMP.
template <typename Preconditioner>
using ConjugateGradient = Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner>;
}  // namespace

LinearSolverConjugateGradient::LinearSolverConjugateGradient(double tolerance, int max_iterations,
                                                             Preconditioner preconditioner, double coarse_cell)
    : tolerance_(tolerance), max_iterations_(max_iterations), preconditioner_(preconditioner),
      coarse_cell_(coarse_cell) {}

SolveStats LinearSolverConjugateGradient::solve(const LinearSystem& system, Eigen::VectorXd& x) {
  switch (preconditioner_) {
    case Preconditioner::incomplete_cholesky: {
      ConjugateGradient<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>> solver;
      return run_iterative(solver, system, x, tolerance_, max_iterations_);
    }
    case Preconditioner::two_level_aggregation:
      return solve_two_level(system, x);
    case Preconditioner::jacobi:
      break;
  }
  ConjugateGradient<Eigen::DiagonalPreconditioner<double>> solver;
  return run_iterative(solver, system, x, tolerance_, max_iterations_);
}

// Eigen's algorithm with the dot products and updates on the threads too (conjugate_gradient_team.hpp).
// The preconditioner lives for one solve: its arrays (about 50 B a particle) are not held
// through the rest of the step, where the neighbour search's peak would add them.
SolveStats LinearSolverConjugateGradient::solve_two_level(const LinearSystem& system, Eigen::VectorXd& x) const {
  TwoLevelAggregationPreconditioner preconditioner;
  preconditioner.set_aggregates(aggregate_by_cells(system.position, system.particle_of_row, coarse_cell_));
  preconditioner.compute(system.matrix);
  if (preconditioner.info() != Eigen::Success) return failed_setup(system, x);
  return conjugate_gradient_team(system.matrix, system.rhs, x, preconditioner, tolerance_, max_iterations_);
}

LinearSolverBiCgStab::LinearSolverBiCgStab(double tolerance, int max_iterations)
    : tolerance_(tolerance), max_iterations_(max_iterations) {}

SolveStats LinearSolverBiCgStab::solve(const LinearSystem& system, Eigen::VectorXd& x) {
  Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>> solver;
  return run_iterative(solver, system, x, tolerance_, max_iterations_);
}

}  // namespace mps
