// A run that blows up stops with the step and the cause (issue 7): a Courant number above 2, a
// diverged pressure solve (non-finite; one that misses its tolerance: unconverged_solves_test.cpp),
// NaN in a named field. Each cause is triggered on a small 2D tank (l0 = 0.05 m, the case's default pnd solver).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "io/case_reader.hpp"
#include "model/errors.hpp"
#include "stepping/simulation.hpp"
#include "stepping/time_step_limits.hpp"

namespace {

// A 0.5 m deep, 0.5 m wide pool at rest in a 1 m x 1 m tank.
nlohmann::json pool_case() {
  return nlohmann::json::parse(R"({
    "dimension": 2, "l0": 0.05,
    "time": {"dt": 0.001, "end": 1.0},
    "geometry": {"tanks": [{"min": [0, 0], "max": [1, 1]}], "fluid_boxes": [{"min": [0, 0], "max": [0.5, 0.5]}]}
  })");
}

// The message of the SimulationFailure that stepping `steps` times throws ("" when none).
std::string failure_of(mps::Simulation& sim, int steps) {
  try {
    for (int k = 0; k < steps; ++k) sim.step();
  } catch (const mps::SimulationFailure& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

// The index of a fluid particle well inside the pool (its pressure is an unknown of the solve).
std::size_t inner_fluid(const mps::Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.is_fluid(i) && std::abs(p.position[i][0] - 0.225) < 1e-9 && std::abs(p.position[i][1] - 0.225) < 1e-9) return i;
  }
  return p.size();
}

// The failure of one step of the pool after `plant` wrote a NaN into the state of a fluid particle
// well inside it (its pressure is an unknown of the solve).
template <typename Plant>
std::string failure_after_planting(mps::Simulation& sim, Plant plant) {
  mps::SimulationState state = sim.state();
  const std::size_t i = inner_fluid(state.particles);
  if (i >= state.particles.size()) return "no fluid particle at (0.225, 0.225)";
  plant(state.particles, i);
  sim.restore(state);
  return failure_of(sim, 1);
}

// A block falling freely from the top of a 4 m tall tank: after k steps u = k g dt (semi-implicit
// Euler), so C = k g dt^2 / l0 = 0.0785 k at dt = 20 ms, l0 = 5 cm: the first step above 2 is k = 26,
// reached after a fall of 0.5 g (26 dt)^2 = 1.3 m, long before the block meets the floor.
TEST(BlowUpCauses, CourantNumberAboveTwoStopsAtTheStepThatPassesIt) {
  auto c = pool_case();
  c["time"]["dt"] = 0.02;
  c["geometry"] = nlohmann::json::parse(
      R"({"tanks": [{"min": [0, 0], "max": [1, 4]}], "fluid_boxes": [{"min": [0.4, 3.7], "max": [0.6, 3.9]}]})");
  mps::Simulation sim(mps::parse_case(c, "case.json"));
  const std::string why = failure_of(sim, 40);
  EXPECT_TRUE(has(why, "Courant number") && has(why, "exceeded 2") && has(why, "at step 26 ")) << why;
  EXPECT_EQ(sim.steps(), 26);
}

// The limit is the layers of the thinnest wall: with one layer the same block stops at the first step
// above 1, k = 13 (C = 1.02).
TEST(BlowUpCauses, TheCourantLimitIsTheLayersOfTheThinnestWall) {
  auto c = pool_case();
  c["time"]["dt"] = 0.02;
  c["geometry"] = nlohmann::json::parse(R"({"tanks": [{"min": [0, 0], "max": [1, 4], "wall_layers": 1}],
                                           "fluid_boxes": [{"min": [0.4, 3.7], "max": [0.6, 3.9]}]})");
  mps::Simulation sim(mps::parse_case(c, "case.json"));
  EXPECT_EQ(sim.courant_limit(), 1);
  const std::string why = failure_of(sim, 40);
  EXPECT_TRUE(has(why, "Courant number") && has(why, "exceeded 1 at step 13 ")) << why;

  // Every kind of wall counts: a tank, a solid box, a solid shape (here a polygon).
  auto walls = pool_case();
  walls["geometry"]["tanks"][0]["wall_layers"] = 4;
  walls["geometry"]["solid_boxes"] = nlohmann::json::parse(R"([{"min": [0.7, 0.0], "max": [0.9, 0.2], "wall_layers": 3}])");
  walls["geometry"]["solids"] =
      nlohmann::json::parse(R"([{"polygon": [[0.6, 0.6], [0.8, 0.6], [0.8, 0.8]], "wall_layers": 2}])");
  EXPECT_EQ(mps::blow_up_courant_limit(mps::parse_case(walls, "case.json")), 2);
  walls["geometry"]["solids"][0]["wall_layers"] = 5;
  EXPECT_EQ(mps::blow_up_courant_limit(mps::parse_case(walls, "case.json")), 3);
  walls["geometry"]["solid_boxes"][0]["wall_layers"] = 6;
  EXPECT_EQ(mps::blow_up_courant_limit(mps::parse_case(walls, "case.json")), 4);
}

// The Courant number is the step's fastest velocity, the end-of-step collision's included: with
// dynamic stabilisation (which acts where the step ends), a particle planted 0.3 l0 from its
// neighbour is pushed out at the end of the step, and the step's Courant number is that speed.
TEST(BlowUpCauses, TheCourantNumberCountsTheVelocityOfTheEndOfStepCollision) {
  auto c = pool_case();
  c["solver"] = {{"collision", "dynamic_stabilisation"}};
  mps::Simulation sim(mps::parse_case(c, "case.json"));
  mps::SimulationState state = sim.state();
  const std::size_t i = inner_fluid(state.particles);
  ASSERT_LT(i, state.particles.size());
  state.particles.position[i][0] += 0.7 * 0.05;  // 0.3 l0 from its right neighbour
  sim.restore(state);
  ASSERT_EQ(failure_of(sim, 1), "");
  double fastest = 0.0;
  const mps::Particles& p = sim.particles();
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.is_fluid(k)) fastest = std::max(fastest, p.velocity[k].norm());
  }
  EXPECT_GT(fastest * 0.001 / 0.05, 0.1);
  EXPECT_DOUBLE_EQ(sim.statistics().courant, fastest * 0.001 / 0.05);
}

// A NaN in the warm start (the last step's pressure) spreads through the solve.
TEST(BlowUpCauses, PressureSolveReturningNonFiniteValuesIsDiverged) {
  mps::Simulation sim(mps::parse_case(pool_case(), "case.json"));
  const std::string why = failure_after_planting(
      sim, [](mps::Particles& p, std::size_t i) { p.pressure[i] = std::numeric_limits<double>::quiet_NaN(); });
  EXPECT_TRUE(has(why, "pressure solve diverged: the linear solver returned non-finite values") &&
              has(why, "at step 1 "))
      << why;
}

// A NaN velocity is named where it first appears, not as a lost particle or a diverged solve later.
TEST(BlowUpCauses, NaNVelocityIsNamedWithTheParticleAndThePhase) {
  mps::Simulation sim(mps::parse_case(pool_case(), "case.json"));
  const std::string why = failure_after_planting(
      sim, [](mps::Particles& p, std::size_t i) { p.velocity[i][1] = std::numeric_limits<double>::quiet_NaN(); });
  EXPECT_TRUE(has(why, "NaN or Inf in field 'velocity' of particle ") && has(why, " after the explicit terms") &&
              has(why, "at step 1 "))
      << why;
  EXPECT_EQ(sim.statistics().particles_lost, 0);
}

}  // namespace
