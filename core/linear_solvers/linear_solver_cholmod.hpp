// SuiteSparse CHOLMOD: a sparse Cholesky factorisation, exact to round-off.
// The pattern changes every step, so each solve analyses and factorises anew.
#pragma once
#include "linear_solvers/linear_solver.hpp"

namespace mps {

class LinearSolverCholmod final : public LinearSolver {
 public:
  SolveStats solve(const LinearSystem& system, Eigen::VectorXd& x) override;
};

}  // namespace mps
