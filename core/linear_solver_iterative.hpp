// Eigen's preconditioned Krylov solvers: conjugate gradient (A is SPD) and BiCGSTAB.
#pragma once
#include "linear_solver.hpp"

namespace mps {

enum class Preconditioner { jacobi, incomplete_cholesky };

class LinearSolverConjugateGradient final : public LinearSolver {
 public:
  LinearSolverConjugateGradient(double tolerance, int max_iterations, Preconditioner preconditioner);
  SolveStats solve(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) override;

 private:
  double tolerance_;
  int max_iterations_;
  Preconditioner preconditioner_;
};

class LinearSolverBiCgStab final : public LinearSolver {
 public:
  LinearSolverBiCgStab(double tolerance, int max_iterations);
  SolveStats solve(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) override;

 private:
  double tolerance_;
  int max_iterations_;
};

}  // namespace mps
