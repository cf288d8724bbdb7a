// The two-level aggregation preconditioner (preconditioner_two_level_aggregation.hpp) on the pressure
// matrix of eq. 14 over a lattice block (kernel 5 at re = 3.1 l0, as paper-divergence) whose outer
// four layers are free-surface (Dirichlet p = 0) particles: CG with it reaches the tolerance in a
// number of iterations that does not grow with the number of particles across (the defining
// property of a two-level method with aggregates of fixed size in l0), gives the direct solution,
// and the preconditioner is symmetric positive definite, as CG needs; on one thread it is the plain
// symmetric Gauss-Seidel cycle, on two (hybrid Gauss-Seidel) still symmetric positive definite with
// the iterations of one. Through a simulation step the pressures match those of the
// Jacobi-preconditioned solve.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "io/case_reader.hpp"
#include "kernels/kernel_lee.hpp"
#include "lattice_fixture.hpp"
#include "linear_solvers/cell_aggregation.hpp"
#include "linear_solvers/linear_solver_iterative.hpp"
#include "linear_solvers/preconditioner_two_level_aggregation.hpp"
#include "stepping/simulation.hpp"

namespace {

constexpr double kRe = 3.1;          // [l0]
constexpr double kCoarseCell = 3.0;  // [l0], the catalogue's default
constexpr double kTolerance = 1e-8;  // the presets' relative residual

// Rows as PoissonPressure::assemble builds them (without the compressibility term):
// a_ii = sum_j w_ij over all neighbours, a_ij = -w_ij for neighbours that are unknowns.
struct PoissonLattice {
  mps::SparseMatrix matrix;
  Eigen::VectorXd rhs;
  std::vector<mps::Vec3> position;
  std::vector<int> particle_of_row;
  double l0 = 0.0;

  explicit PoissonLattice(int cells_per_side) {
    LatticeBlock block(2, cells_per_side, kRe);
    l0 = block.l0;
    const mps::KernelLee kernel;
    const double re = kRe * block.l0;
    std::vector<int> row_of(block.particles.size(), -1);
    for (std::size_t i = 0; i < block.particles.size(); ++i) {
      if (!block.interior(i, kRe)) continue;
      row_of[i] = static_cast<int>(particle_of_row.size());
      particle_of_row.push_back(static_cast<int>(i));
    }
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t i = 0; i < block.particles.size(); ++i) {
      if (row_of[i] < 0) continue;
      double diagonal = 0.0;
      for (std::size_t k = block.neighbours.begin(i); k < block.neighbours.end(i); ++k) {
        const int neighbour = block.neighbours.neighbour(k);
        const double w = kernel.weight(mps::pair_distance(block.particles.position, i, neighbour), re);
        diagonal += w;
        const int j = row_of[neighbour];
        if (j >= 0) entries.emplace_back(row_of[i], j, -w);
      }
      entries.emplace_back(row_of[i], row_of[i], diagonal);
    }
    position = block.particles.position;
    const long rows = static_cast<long>(particle_of_row.size());
    matrix.resize(rows, rows);
    matrix.setFromTriplets(entries.begin(), entries.end());
    rhs = Eigen::VectorXd::Ones(rows);  // a uniform source, like the hydrostatic column's
  }
};

// Runs the enclosed code on `threads` OpenMP threads (the suite runs with OMP_NUM_THREADS=1).
class Threads {
 public:
  explicit Threads(int threads) : before_(omp_get_max_threads()) { omp_set_num_threads(threads); }
  ~Threads() { omp_set_num_threads(before_); }

 private:
  int before_;
};

template <typename Preconditioner>
using ConjugateGradient = Eigen::ConjugateGradient<mps::SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner>;

// Iterations of CG from zero to kTolerance; the solution goes to x.
int two_level_iterations(const PoissonLattice& system, Eigen::VectorXd& x) {
  ConjugateGradient<mps::TwoLevelAggregationPreconditioner> cg;
  cg.setTolerance(kTolerance);
  cg.preconditioner().set_aggregates(mps::aggregate_by_cells(system.position, system.particle_of_row, kCoarseCell * system.l0));
  cg.compute(system.matrix);
  x = cg.solve(system.rhs);
  EXPECT_EQ(cg.info(), Eigen::Success);
  return static_cast<int>(cg.iterations());
}

int jacobi_iterations(const PoissonLattice& system) {
  ConjugateGradient<Eigen::DiagonalPreconditioner<double>> cg;
  cg.setTolerance(kTolerance);
  cg.compute(system.matrix);
  const Eigen::VectorXd x = cg.solve(system.rhs);
  EXPECT_EQ(cg.info(), Eigen::Success);
  return static_cast<int>(cg.iterations());
}

TEST(TwoLevelAggregation, cells_group_the_unknowns_by_place) {
  // A 12 x 12 lattice of spacing 1 in cells of side 3: 16 aggregates of 9 unknowns each. Every
  // other particle is a row (in reverse order); the others, shifted by (-1.5, -1.5), are no
  // unknowns: they must neither move the grid nor join an aggregate.
  std::vector<mps::Vec3> position;
  std::vector<int> particle_of_row;
  for (int j = 0; j < 12; ++j) {
    for (int i = 0; i < 12; ++i) {
      position.emplace_back(i - 1.5, j - 1.5, 0.0);
      position.emplace_back(i, j, 0.0);
      particle_of_row.insert(particle_of_row.begin(), static_cast<int>(position.size()) - 1);
    }
  }
  const mps::Aggregation aggregation = mps::aggregate_by_cells(position, particle_of_row, 3.0);
  ASSERT_EQ(aggregation.count, 16);
  ASSERT_EQ(aggregation.of_row.size(), particle_of_row.size());
  const auto cell = [&](std::size_t r) {
    const mps::Vec3& x = position[particle_of_row[r]];
    return std::make_pair(int(x.x()) / 3, int(x.y()) / 3);
  };
  for (std::size_t r = 0; r < particle_of_row.size(); ++r) {
    for (std::size_t q = 0; q < particle_of_row.size(); ++q) {
      EXPECT_EQ(aggregation.of_row[r] == aggregation.of_row[q], cell(r) == cell(q)) << r << " " << q;
    }
  }
}

TEST(TwoLevelAggregation, iterations_do_not_grow_with_resolution) {
  // 48 and 96 particles across: 4x the unknowns. Jacobi-preconditioned CG needs about twice the
  // iterations on the finer one (its count grows with the particles across); that ratio is checked
  // too, to show the two sizes are far enough apart to expose growth.
  const PoissonLattice coarse(48), fine(96);
  Eigen::VectorXd x;
  const int two_level_coarse = two_level_iterations(coarse, x);
  const int two_level_fine = two_level_iterations(fine, x);
  const int jacobi_coarse = jacobi_iterations(coarse);
  const int jacobi_fine = jacobi_iterations(fine);
  std::printf("iterations to %g: two-level %d -> %d, Jacobi %d -> %d (%ld -> %ld unknowns)\n", kTolerance,
              two_level_coarse, two_level_fine, jacobi_coarse, jacobi_fine, static_cast<long>(coarse.rhs.size()),
              static_cast<long>(fine.rhs.size()));
  EXPECT_LE(two_level_fine, 1.3 * two_level_coarse);
  EXPECT_GE(jacobi_fine, 1.6 * jacobi_coarse);
  EXPECT_LT(two_level_fine, jacobi_fine);
}

TEST(TwoLevelAggregation, solution_matches_a_direct_solve) {
  const PoissonLattice system(64);
  Eigen::VectorXd x;
  two_level_iterations(system, x);
  const Eigen::SparseMatrix<double> column_major = system.matrix;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(column_major);
  const Eigen::VectorXd exact = direct.solve(system.rhs);
  // The residual, computed here, is what CG was asked for. The error it leaves is A^-1 r, at most
  // ||r|| / lambda_min; the uniform source lies mostly (81 %) along the lowest mode (sin x sin y),
  // so ||x|| is near ||b|| / lambda_min and the relative error at most about 1.2 times the
  // relative residual: 2e-8 (found: 3e-10, CG's last step overshoots the tolerance).
  EXPECT_LE((system.rhs - system.matrix * x).norm() / system.rhs.norm(), kTolerance);
  EXPECT_LE((x - exact).norm() / exact.norm(), 2e-8);
}

Eigen::VectorXd random_vector(long n, std::mt19937& random) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd u(n);
  for (long i = 0; i < n; ++i) u[i] = normal(random);
  return u;
}

// u^T M v = v^T M u and v^T M v > 0 for random u, v, with M set up and applied on `threads` threads.
void expect_symmetric_positive_definite(int threads) {
  const Threads scope(threads);
  const PoissonLattice system(40);
  mps::TwoLevelAggregationPreconditioner m;
  m.set_aggregates(mps::aggregate_by_cells(system.position, system.particle_of_row, kCoarseCell * system.l0));
  m.compute(system.matrix);
  ASSERT_EQ(m.info(), Eigen::Success);
  std::mt19937 random(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd u = random_vector(system.rhs.size(), random), v = random_vector(system.rhs.size(), random);
    const Eigen::VectorXd mu = m.solve(u), mv = m.solve(v);
    // Round-off of one cycle: a few 1e-16 of the products' size.
    EXPECT_NEAR(u.dot(mv), v.dot(mu), 1e-12 * u.norm() * mv.norm());
    EXPECT_GT(v.dot(mv), 0.0);
  }
}

TEST(TwoLevelAggregation, preconditioner_is_symmetric_positive_definite) { expect_symmetric_positive_definite(1); }

// Hybrid Gauss-Seidel: each thread's block swept with the other blocks' values from before the
// sweep; a race or a backward sweep that read another block's new values would break the symmetry.
TEST(TwoLevelAggregation, preconditioner_on_two_threads_is_symmetric_positive_definite) {
  expect_symmetric_positive_definite(2);
}

// One thread: the cycle of the header, plain Gauss-Seidel, here written with Eigen's triangular
// solves: (D + L) z1 = r, z2 = z1 + R^T A_c^-1 R (r - A z1), (D + U) z = r - L z2. The two differ by
// round-off only (A_c's entries summed in another order; cond(A_c) is about 100 on this lattice).
// Two threads sweep two blocks, which changes the cycle (by far more than round-off).
TEST(TwoLevelAggregation, one_thread_gives_the_gauss_seidel_cycle_and_two_threads_another) {
  const PoissonLattice system(40);
  const mps::Aggregation aggregation = mps::aggregate_by_cells(system.position, system.particle_of_row, kCoarseCell * system.l0);
  const long n = system.rhs.size();
  const Eigen::SparseMatrix<double> a = system.matrix;
  Eigen::SparseMatrix<double> r(aggregation.count, n);
  std::vector<Eigen::Triplet<double>> ones;
  for (long i = 0; i < n; ++i) ones.emplace_back(aggregation.of_row[i], i, 1.0);
  r.setFromTriplets(ones.begin(), ones.end());
  const Eigen::SparseMatrix<double> coarse = r * a * r.transpose();
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_solver(coarse);
  const Eigen::SparseMatrix<double> strictly_lower = a.triangularView<Eigen::StrictlyLower>();

  std::mt19937 random(11);
  const Eigen::VectorXd b = random_vector(n, random);
  const Eigen::VectorXd z1 = a.triangularView<Eigen::Lower>().solve(b);
  const Eigen::VectorXd z2 = z1 + r.transpose() * coarse_solver.solve(r * (b - a * z1));
  const Eigen::VectorXd reference = a.triangularView<Eigen::Upper>().solve(b - strictly_lower * z2);

  Eigen::VectorXd cycle[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const Threads scope(threads);
    mps::TwoLevelAggregationPreconditioner m;
    m.set_aggregates(aggregation);
    m.compute(system.matrix);
    cycle[threads - 1] = m.solve(b);
  }
  EXPECT_LE((cycle[0] - reference).norm(), 1e-12 * reference.norm());
  EXPECT_GT((cycle[1] - reference).norm(), 1e-6 * reference.norm());
}

// On two threads only the rows that couple across the block boundary (three lattice rows on each
// side: 15 % of the unknowns at 48 across, 7 % at 96) lose their Gauss-Seidel update; the coarse
// solve is the same. So CG needs about the iterations of one thread (within 20 %), they do not grow with
// resolution either, and the solution has the residual asked for.
TEST(TwoLevelAggregation, two_threads_need_the_iterations_of_one) {
  const PoissonLattice coarse(48), fine(96);
  int iterations[2][2];
  for (int threads = 1; threads <= 2; ++threads) {
    const Threads scope(threads);
    int size = 0;
    for (const PoissonLattice* system : {&coarse, &fine}) {
      Eigen::VectorXd x;
      iterations[threads - 1][size++] = two_level_iterations(*system, x);
      EXPECT_LE((system->rhs - system->matrix * x).norm() / system->rhs.norm(), kTolerance);
    }
  }
  std::printf("iterations to %g, 48 and 96 across: one thread %d, %d; two threads %d, %d\n", kTolerance,
              iterations[0][0], iterations[0][1], iterations[1][0], iterations[1][1]);
  for (int size = 0; size < 2; ++size) {
    EXPECT_LE(iterations[1][size], 1.2 * iterations[0][size]);
    EXPECT_GE(iterations[1][size], iterations[0][size] / 1.2);
  }
  EXPECT_LE(iterations[1][1], 1.3 * iterations[1][0]);
}

TEST(TwoLevelAggregation, conjugate_gradient_solver_uses_the_positions) {
  // The catalogue's solver (cg, preconditioner two_level_aggregation) through the LinearSolver face.
  const PoissonLattice system(48);
  mps::LinearSolverConjugateGradient solver(kTolerance, 200, mps::Preconditioner::two_level_aggregation,
                                            kCoarseCell * system.l0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(system.rhs.size());
  const mps::SolveStats stats = solver.solve(mps::LinearSystem{system.matrix, system.rhs, system.position, system.particle_of_row}, x);
  EXPECT_TRUE(stats.converged);
  EXPECT_LE(stats.relative_residual, kTolerance);
  Eigen::VectorXd reference;
  EXPECT_EQ(stats.iterations, two_level_iterations(system, reference));
  EXPECT_LE((x - reference).norm(), 1e-14 * reference.norm());
}

// The pressures of one step of a pool at rest (0.5 m deep, l0 = 2 cm, paper-divergence's PPE: eq. 28,
// kernel 5 at 3.1 l0, lambda 30; the solver's own assembly) with each preconditioner, both solved to a relative residual of 1e-10:
// the difference is the two solves' errors, each about the tolerance for this smooth, hydrostatic-like
// field (see solution_matches_a_direct_solve): 1e-9, ten times the tolerance, of the field's size
// (found: 4e-12).
TEST(TwoLevelAggregation, pressures_of_a_step_match_the_jacobi_solve) {
  std::vector<double> pressure[2];
  int iterations[2] = {0, 0};
  const char* names[2] = {"jacobi", "two_level_aggregation"};
  for (int run = 0; run < 2; ++run) {
    const auto c = nlohmann::json::parse(R"({
      "dimension": 2, "l0": 0.02,
      "time": {"dt": 0.001, "end": 1.0},
      "geometry": {"tanks": [{"min": [0, 0], "max": [1, 1]}], "fluid_boxes": [{"min": [0, 0], "max": [0.5, 0.5]}]},
      "solver": {"kernel": "lee", "pressure": "mixed", "gamma": 0.01, "lambda": "corrected",
                 "radii": {"number_density": 3.1, "gradient": 3.1, "laplacian": 3.1},
                 "linear_solver": {"tolerance": 1e-10}}
    })");
    mps::CaseSpec spec = mps::parse_case(c, "case.json");
    spec.solver.linear_solver.preconditioner = names[run];
    mps::Simulation sim(spec);
    sim.step();
    pressure[run] = sim.state().particles.pressure;
    iterations[run] = sim.statistics().solver_iterations_last;
  }
  const Eigen::Map<const Eigen::VectorXd> jacobi(pressure[0].data(), pressure[0].size());
  const Eigen::Map<const Eigen::VectorXd> two_level(pressure[1].data(), pressure[1].size());
  ASSERT_GT(jacobi.maxCoeff(), 0.0);
  EXPECT_LE((two_level - jacobi).norm(), 1e-9 * jacobi.norm());
  EXPECT_LT(iterations[1], iterations[0]);
}

// Gauss-Seidel divides by a_ii: a matrix that is not positive definite on its diagonal is reported
// as a failed solve (the step then stops the run), not swept; x stays the first guess.
TEST(TwoLevelAggregation, a_row_without_a_positive_diagonal_is_a_failed_solve) {
  PoissonLattice system(12);
  system.matrix.coeffRef(3, 3) = 0.0;
  mps::LinearSolverConjugateGradient solver(kTolerance, 200, mps::Preconditioner::two_level_aggregation,
                                            kCoarseCell * system.l0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(system.rhs.size());
  const mps::SolveStats stats = solver.solve(mps::LinearSystem{system.matrix, system.rhs, system.position, system.particle_of_row}, x);
  EXPECT_FALSE(stats.converged);
  EXPECT_NE(std::string(stats.failure).find("preconditioner could not be set up"), std::string::npos) << stats.failure;
  EXPECT_DOUBLE_EQ(stats.relative_residual, 1.0);  // of x = 0
}

}  // namespace
