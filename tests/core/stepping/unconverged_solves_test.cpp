// A pressure solve that misses its tolerance is a failure, said (issue 25): the linear solvers report
// it (CHOLMOD's failed factorisation included, which returned a residual of 0 before), and the step
// stops the run there unless solver.linear_solver.on_unconverged = "warn", which counts it and goes on.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/case_reader.hpp"
#include "linear_solvers/linear_solver_cholmod.hpp"
#include "model/errors.hpp"
#include "stepping/simulation.hpp"

namespace {

bool has(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

// The Laplacian of a chain of three particles with no Dirichlet row (a fluid region with neither a free
// surface nor compressibility): constants are its null space, and Cholesky's last pivot is 1 - 1 = 0
// exactly.
struct SingularChain {
  mps::SparseMatrix matrix{3, 3};
  Eigen::VectorXd rhs = Eigen::Vector3d(1.0, 0.0, -0.5);
  std::vector<mps::Vec3> position{mps::Vec3::Zero(), mps::Vec3::UnitX(), 2.0 * mps::Vec3::UnitX()};
  std::vector<int> particle_of_row{0, 1, 2};
  SingularChain() {
    const double a[3][3] = {{1, -1, 0}, {-1, 2, -1}, {0, -1, 1}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (a[i][j] != 0.0) matrix.insert(i, j) = a[i][j];
    matrix.makeCompressed();
  }
  mps::LinearSystem system() const { return {matrix, rhs, position, particle_of_row}; }
};

TEST(UnconvergedSolves, SingularCholmodFactorisationIsReportedNotAccepted) {
  const SingularChain chain;
  Eigen::VectorXd x = Eigen::Vector3d(0.0, 0.0, 0.0);  // the first guess: kept, and no result
  const mps::SolveStats stats = mps::LinearSolverCholmod().solve(chain.system(), x);
  EXPECT_FALSE(stats.converged);
  EXPECT_TRUE(has(stats.failure, "the CHOLMOD factorisation failed")) << stats.failure;
  // The residual of what it leaves, x = 0: |b| / |b|.
  EXPECT_DOUBLE_EQ(stats.relative_residual, 1.0);
  EXPECT_EQ(x, Eigen::Vector3d(0.0, 0.0, 0.0));
}

TEST(UnconvergedSolves, RegularCholmodSolveConverges) {
  SingularChain chain;
  chain.matrix.coeffRef(2, 2) = 2.0;  // a Dirichlet neighbour beyond the last particle
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  const mps::SolveStats stats = mps::LinearSolverCholmod().solve(chain.system(), x);
  EXPECT_TRUE(stats.converged) << stats.failure;
  EXPECT_LT(stats.relative_residual, 1e-14);
}

// A 0.5 m deep pool at rest in a 1 m x 1 m tank (l0 = 0.05 m); one conjugate-gradient iteration from
// p = 0 cannot meet the tolerance of 1e-8.
mps::CaseSpec one_iteration_pool(const std::string& on_unconverged) {
  auto c = nlohmann::json::parse(R"({
    "dimension": 2, "l0": 0.05,
    "time": {"dt": 0.001, "end": 1.0},
    "geometry": {"tanks": [{"min": [0, 0], "max": [1, 1]}], "fluid_boxes": [{"min": [0, 0], "max": [0.5, 0.5]}]},
    "solver": {"linear_solver": {"name": "cg", "max_iterations": 1}}
  })");
  c["solver"]["linear_solver"]["on_unconverged"] = on_unconverged;
  return mps::parse_case(c, "case.json");
}

TEST(UnconvergedSolves, SolveAtItsIterationLimitStopsTheRunWithTheResidualAndAdvice) {
  mps::Simulation sim(one_iteration_pool("stop"));
  std::string why;
  try {
    sim.step();
  } catch (const mps::SimulationFailure& e) {
    why = e.what();
  }
  EXPECT_TRUE(has(why, "pressure solve did not converge at step 1 (t = 0 s): relative residual ") &&
              has(why, " after 1 iterations: it reached its iteration limit (raise solver.linear_solver.max_iterations") &&
              has(why, "solver.linear_solver.on_unconverged = \"warn\" goes on regardless"))
      << why;
  EXPECT_EQ(sim.statistics().unconverged_solves, 1);
  EXPECT_EQ(sim.statistics().worst_unconverged_step, 1);
  EXPECT_GT(sim.statistics().worst_unconverged_residual, 1e-8);
  EXPECT_EQ(sim.unconverged_solves_warning(), "");  // it stopped: nothing went on to warn about
}

TEST(UnconvergedSolves, WarnCountsEverySolveGoesOnAndSaysSo) {
  mps::Simulation sim(one_iteration_pool("warn"));
  for (int k = 0; k < 3; ++k) sim.step();
  EXPECT_EQ(sim.steps(), 3);
  EXPECT_EQ(sim.statistics().unconverged_solves, 3);
  EXPECT_GE(sim.statistics().worst_unconverged_step, 1);
  EXPECT_LE(sim.statistics().worst_unconverged_step, 3);
  const std::string warning = sim.unconverged_solves_warning();
  EXPECT_TRUE(has(warning, "3 pressure solves did not converge and the run went on")) << warning;
}

TEST(UnconvergedSolves, AnUnknownPolicyIsRefusedWithTheFieldAndTheChoices) {
  std::string why;
  try {
    one_iteration_pool("ignore");
  } catch (const mps::InputError& e) {
    why = e.what();
  }
  EXPECT_TRUE(has(why, "solver.linear_solver.on_unconverged") && has(why, "'ignore'") && has(why, "stop, warn"))
      << why;
}

}  // namespace
