// Preconditioned conjugate gradient run by one OpenMP team, with the two-level aggregation
// preconditioner: operation for operation the algorithm of Eigen's ConjugateGradient
// (Eigen/src/IterativeLinearSolvers/ConjugateGradient.h: the residual r = b - A x, the stopping test
// ||r||^2 < tolerance^2 ||b||^2, the same updates). Eigen shares only the product A p among threads;
// the dot products and vector updates (a tenth of an iteration at 87,000 unknowns) ran on one, and
// each product and cycle opened a parallel region of its own. Here the whole solve is one region:
// thread t owns the rows of its preconditioner block for the product, the updates and its share of
// each dot product, the shares added in thread order. On one thread every operation is Eigen's on
// the whole vector, so the iterates are those of Eigen's solver to the bit.
#pragma once
#include "linear_solvers/linear_solver.hpp"
#include "linear_solvers/preconditioner_two_level_aggregation.hpp"

namespace mps {

// x: the first guess in, the solution out; m: set up on a (compute(a)).
SolveStats conjugate_gradient_team(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                   const TwoLevelAggregationPreconditioner& m, double tolerance, int max_iterations);

}  // namespace mps
