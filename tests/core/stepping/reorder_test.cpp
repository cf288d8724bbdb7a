// A run that reorders its particles by cell (solver.reorder_interval, issue 27) against one that
// does not: the same state particle by particle (matched by id) to round-off, the k-epsilon fields
// carried along, the probes reading the same walls; and a run restored from its state repeats the
// uninterrupted one bit for bit. A small 2D dam break (l0 = 0.04 m, 400 fluid particles).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/case_reader.hpp"
#include "model/cell_order.hpp"
#include "stepping/simulation.hpp"

namespace {

nlohmann::json dam_break(int reorder_interval) {
  nlohmann::json c = nlohmann::json::parse(R"({
    "dimension": 2, "l0": 0.04,
    "time": {"dt": 0.004, "end": 1.0},
    "geometry": {"tanks": [{"min": [0, 0], "max": [1.6, 1.0]}], "fluid_boxes": [{"min": [0, 0], "max": [0.8, 0.8]}]},
    "solver": {"collision": "koshizuka", "turbulence": "k_epsilon", "linear_solver": {"tolerance": 1e-12}},
    "probes": [{"name": "floor", "position": [1.2, 0]}, {"name": "wall", "position": [1.6, 0.1]}]
  })");
  c["solver"]["reorder_interval"] = reorder_interval;
  return c;
}

// The largest difference of a field, particle by particle in id order, over the largest value.
template <typename Value, typename Norm>
double relative_difference(const mps::Particles& a, const std::vector<Value>& of_a, const mps::Particles& b,
                           const std::vector<Value>& of_b, Norm norm) {
  const std::vector<std::int32_t> place_a = mps::place_of_id(a.id), place_b = mps::place_of_id(b.id);
  double difference = 0.0, largest = 0.0;
  for (std::size_t s = 0; s < place_a.size(); ++s) {
    difference = std::max(difference, norm(of_a[place_a[s]] - of_b[place_b[s]]));
    largest = std::max(largest, norm(of_a[place_a[s]]));
  }
  return difference / largest;
}

const auto vector_norm = [](const mps::Vec3& v) { return v.norm(); };
const auto scalar_norm = [](double v) { return std::abs(v); };

TEST(Reorder, ReorderedRunGivesTheStateOfTheRunInSceneOrderToRoundOff) {
  mps::Simulation plain(mps::parse_case(dam_break(0), "case.json"));
  mps::Simulation reordered(mps::parse_case(dam_break(4), "case.json"));
  for (int k = 0; k < 30; ++k) {
    plain.step();
    reordered.step();
    // Within a run the probes read the same walls, to round-off of the pressure.
    const std::vector<double> a = plain.probes().read(plain.particles());
    const std::vector<double> b = reordered.probes().read(reordered.particles());
    for (std::size_t p = 0; p < a.size(); ++p) EXPECT_NEAR(a[p], b[p], 1e-6 * std::max(1.0, std::abs(a[p]))) << k;
  }
  const mps::Particles& a = plain.particles();
  const mps::Particles& b = reordered.particles();
  ASSERT_NE(a.id, b.id) << "the run did not reorder";
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a.type[mps::place_of_id(a.id)[s]], b.type[mps::place_of_id(b.id)[s]]) << "particle " << s;
  }
  EXPECT_LT(relative_difference(a, a.position, b, b.position, vector_norm), 1e-12);
  EXPECT_LT(relative_difference(a, a.velocity, b, b.velocity, vector_norm), 1e-9);
  EXPECT_LT(relative_difference(a, a.pressure, b, b.pressure, scalar_norm), 1e-9);
  EXPECT_LT(relative_difference(a, a.number_density, b, b.number_density, scalar_norm), 1e-12);
  // k and eps are carried with their particles.
  const mps::SimulationState state_a = plain.state(), state_b = reordered.state();
  const auto& ka = state_a.model_fields.at("turbulence");
  const auto& kb = state_b.model_fields.at("turbulence");
  ASSERT_EQ(ka.size(), 2u);
  for (std::size_t f = 0; f < ka.size(); ++f) EXPECT_LT(relative_difference(a, ka[f], b, kb[f], scalar_norm), 1e-9);
}

TEST(Reorder, ARunRestoredFromItsStateRepeatsTheUninterruptedOneBitForBit) {
  const mps::CaseSpec spec = mps::parse_case(dam_break(3), "case.json");
  mps::Simulation uninterrupted(spec);
  for (int k = 0; k < 40; ++k) uninterrupted.step();
  mps::Simulation first(spec);
  for (int k = 0; k < 32; ++k) first.step();  // the last reordering at step 30, the next at 33
  mps::Simulation resumed(spec);
  resumed.restore(first.state());
  // Restored in the order of step 30, not the one of a new run: the probes read the same walls.
  ASSERT_NE(resumed.particles().id, mps::Simulation(spec).particles().id);
  EXPECT_EQ(resumed.probes().read(resumed.particles()), first.probes().read(first.particles()));
  for (int k = 32; k < 40; ++k) resumed.step();
  const mps::SimulationState a = uninterrupted.state(), b = resumed.state();
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.particles.position, b.particles.position);
  EXPECT_EQ(a.particles.velocity, b.particles.velocity);
  EXPECT_EQ(a.particles.pressure, b.particles.pressure);
  EXPECT_EQ(a.particles.number_density, b.particles.number_density);
  EXPECT_EQ(a.model_fields, b.model_fields);
  EXPECT_EQ(uninterrupted.probes().read(uninterrupted.particles()), resumed.probes().read(resumed.particles()));
}

}  // namespace
