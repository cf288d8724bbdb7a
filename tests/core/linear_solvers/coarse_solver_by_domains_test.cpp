// The coarse solve by domains (coarse_solver_by_domains.hpp) is an exact solve: on a grid operator
// like the two-level preconditioner's coarse systems (9-point couplings, a positive diagonal shift
// for the Dirichlet rows), cut into 1, 2 or 3 domains and solved by a team of 1 or 2 threads, it
// gives Eigen's LDLT solution to rounding; the cut goes across the grid's long side (a separator of
// one column of points; across a 3D block, a plane), a cut whose separator s has s^3 > 4 n^2 (three
// slabs of a cube) falls back to one domain, a 3D block whose halving separator s has s^3 > 3e7 goes
// to CHOLMOD whole, and a matrix that is not positive definite is refused either way.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/SparseCholesky>
#include <random>
#include <vector>

#include "grid_operator.hpp"
#include "linear_solvers/coarse_solver_by_domains.hpp"

namespace {

// x from solve_in_team on `threads` threads, b handed in as one share per thread (b - c, c, ...).
Eigen::VectorXd solve(const mps::CoarseSolverByDomains& solver, const Eigen::VectorXd& b, int threads) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<std::vector<double>> shares(threads, std::vector<double>(b.size(), 0.0));
  for (long c = 0; c < b.size(); ++c) {
    double rest = b[c];
    for (int t = 1; t < threads; ++t) rest -= (shares[t][c] = uniform(random));
    shares[0][c] = rest;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Constant(b.size(), 1e300);  // every entry must be written
  mps::TeamBarrier barrier(threads);
#pragma omp parallel num_threads(threads)
  solver.solve_in_team(shares, x, barrier);
  return x;
}

double relative_error(const GridSystem& g, const mps::CoarseSolverByDomains& solver, int threads) {
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(g.matrix.rows(), -1.0, 2.0);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(g.matrix);
  const Eigen::VectorXd expected = direct.solve(b);
  return (solve(solver, b, threads) - expected).norm() / expected.norm();
}

// Asked for `domains`, the solver makes one domain without a separator and solves exactly.
void expect_one_exact_domain(const GridSystem& g, int domains, int threads) {
  mps::CoarseSolverByDomains solver;
  ASSERT_TRUE(solver.factorize(g.matrix, g.point, domains));
  EXPECT_EQ(solver.domain_count(), 1);
  EXPECT_EQ(solver.separator_size(), 0);
  EXPECT_LT(relative_error(g, solver, threads), 1e-12);
}

TEST(CoarseSolverByDomains, one_domain_on_one_thread_is_the_direct_solve) {
  expect_one_exact_domain(grid(40, 20, 1, 0.05), 1, 1);
}

TEST(CoarseSolverByDomains, two_domains_cut_across_the_long_side_and_solve_exactly) {
  const GridSystem g = grid(40, 20, 1, 0.05);
  mps::CoarseSolverByDomains solver;
  ASSERT_TRUE(solver.factorize(g.matrix, g.point, 2));
  EXPECT_EQ(solver.domain_count(), 2);
  EXPECT_EQ(solver.separator_size(), 20);  // the column x = 20, coupled to x = 19
  EXPECT_LT(relative_error(g, solver, 2), 1e-12);
  EXPECT_LT(relative_error(g, solver, 1), 1e-12);  // both domains on one thread
}

TEST(CoarseSolverByDomains, three_domains_on_a_team_of_two) {
  const GridSystem g = grid(60, 20, 1, 0.05);
  mps::CoarseSolverByDomains solver;
  ASSERT_TRUE(solver.factorize(g.matrix, g.point, 3));
  EXPECT_EQ(solver.domain_count(), 3);
  EXPECT_EQ(solver.separator_size(), 40);  // the columns x = 20 and x = 40
  EXPECT_LT(relative_error(g, solver, 2), 1e-12);
}

TEST(CoarseSolverByDomains, a_3d_block_cut_in_two_keeps_its_domains_and_solves_exactly) {
  const GridSystem g = grid(14, 12, 12, 0.05);
  mps::CoarseSolverByDomains solver;
  ASSERT_TRUE(solver.factorize(g.matrix, g.point, 2));
  EXPECT_EQ(solver.domain_count(), 2);
  EXPECT_EQ(solver.separator_size(), 144);  // the plane x = 7: 144^3 < 4 x 2016^2
  EXPECT_LT(relative_error(g, solver, 2), 1e-12);
}

TEST(CoarseSolverByDomains, a_separator_with_a_cube_above_four_n_squared_falls_back_to_one_domain) {
  // Three slabs of a 12^3 block: two planes of 144, 288^3 = 2.4e7 > 4 x 1728^2 = 1.2e7.
  expect_one_exact_domain(grid(12, 12, 12, 0.05), 3, 2);
}

TEST(CoarseSolverByDomains, large_fronts_go_to_cholmod_whole_and_solve_exactly) {
  const GridSystem g = grid(20, 20, 20, 0.05);  // halved by a plane of 400: 400^3 = 6.4e7
  for (const int domains : {1, 2}) {
    mps::CoarseSolverByDomains solver;
    ASSERT_TRUE(solver.factorize(g.matrix, g.point, domains));
    EXPECT_TRUE(solver.supernodal());
    EXPECT_EQ(solver.domain_count(), 0);
    EXPECT_LT(relative_error(g, solver, 1), 1e-12);
    EXPECT_LT(relative_error(g, solver, 2), 1e-12);
  }
}

TEST(CoarseSolverByDomains, smaller_fronts_keep_the_domains) {
  const GridSystem g = grid(16, 16, 16, 0.05);  // a plane of 256: 256^3 = 1.7e7
  mps::CoarseSolverByDomains solver;
  ASSERT_TRUE(solver.factorize(g.matrix, g.point, 2));
  EXPECT_FALSE(solver.supernodal());
  EXPECT_EQ(solver.domain_count(), 2);
}

TEST(CoarseSolverByDomains, cholmod_refuses_a_matrix_that_is_not_positive_definite) {
  GridSystem g = grid(20, 20, 20, 0.05);
  g.matrix.coeffRef(5, 5) = -1.0;
  mps::CoarseSolverByDomains solver;
  EXPECT_FALSE(solver.factorize(g.matrix, g.point, 1));
}

TEST(CoarseSolverByDomains, a_matrix_that_is_not_positive_definite_is_refused) {
  GridSystem g = grid(40, 20, 1, 0.05);
  g.matrix.coeffRef(5, 5) = 0.0;  // indefinite: the first domain's factor gets a pivot that is not positive
  mps::CoarseSolverByDomains solver;
  EXPECT_FALSE(solver.factorize(g.matrix, g.point, 2));
}

}  // namespace
