// A run that blows up stops with the step and the cause (issue 7): a Courant number above 2, a
// diverged pressure solve (non-finite; one that misses its tolerance: unconverged_solves_test.cpp),
// NaN in a named field. Each cause is triggered on a small 2D tank (l0 = 0.05 m, the case's default pnd solver).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "io/case_reader.hpp"
#include "model/errors.hpp"
#include "stepping/simulation.hpp"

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
