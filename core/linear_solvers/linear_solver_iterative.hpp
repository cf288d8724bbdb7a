// Eigen's preconditioned Krylov solvers: conjugate gradient (A is SPD) and BiCGSTAB.
#pragma once
#include "linear_solvers/linear_solver.hpp"

namespace mps {

// two_level_aggregation: preconditioner_two_level_aggregation.hpp, aggregates of coarse_cell [m].
enum class Preconditioner { jacobi, incomplete_cholesky, two_level_aggregation };

class LinearSolverConjugateGradient final : public LinearSolver {
 public:
  LinearSolverConjugateGradient(double tolerance, int max_iterations, Preconditioner preconditioner,
                                double coarse_cell = 0.0);
  SolveStats solve(const LinearSystem& system, Eigen::VectorXd& x) override;

 private:
  SolveStats solve_two_level(const LinearSystem& system, Eigen::VectorXd& x) const;

  double tolerance_;
  int max_iterations_;
  Preconditioner preconditioner_;
  double coarse_cell_;
};

class LinearSolverBiCgStab final : public LinearSolver {
 public:
  LinearSolverBiCgStab(double tolerance, int max_iterations);
  SolveStats solve(const LinearSystem& system, Eigen::VectorXd& x) override;

 private:
  double tolerance_;
  int max_iterations_;
};

}  // namespace mps
