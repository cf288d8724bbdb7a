// The particle loops' schedule (loop_schedule.hpp) decides only which thread computes a particle,
// never how: on two threads a collapsing water column (paper-divergence's models) gives the same
// positions, velocities and pressures, bit for bit, with static shares and with dynamic chunks of
// 7 particles (so that nearly every chunk changes thread), including the neighbour search, whose
// blocks follow the same choice.
#include <gtest/gtest.h>
#include <omp.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "io/case_reader.hpp"
#include "parallel/loop_schedule.hpp"
#include "stepping/simulation.hpp"

namespace {

mps::Particles run_column(omp_sched_t kind, int chunk) {
  const auto c = nlohmann::json::parse(R"({
    "dimension": 2, "l0": 0.02,
    "time": {"dt": 0.002, "end": 1.0},
    "geometry": {"tanks": [{"min": [0, 0], "max": [1.2, 1]}], "fluid_boxes": [{"min": [0, 0], "max": [0.3, 0.6]}]},
    "solver": {"kernel": "lee", "pressure": "mixed", "gamma": 0.01, "lambda": "corrected",
               "radii": {"number_density": 3.1, "gradient": 3.1, "laplacian": 3.1}}
  })");
  mps::Simulation sim(mps::parse_case(c, "case.json"));
  omp_set_schedule(kind, chunk);  // after the constructor, which sets the default
  EXPECT_EQ(mps::loops_share_statically(), kind == omp_sched_static);
  for (int step = 0; step < 40; ++step) sim.step();
  return sim.state().particles;
}

TEST(LoopSchedule, StaticAndDynamicSharesGiveTheSameResultsBitForBit) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  const mps::Particles shared = run_column(omp_sched_static, 0);
  const mps::Particles dealt = run_column(omp_sched_dynamic, 7);
  omp_set_num_threads(before);
  ASSERT_EQ(shared.size(), dealt.size());
  double fastest = 0.0;
  for (std::size_t i = 0; i < shared.size(); ++i) {
    EXPECT_EQ(shared.position[i], dealt.position[i]) << i;
    EXPECT_EQ(shared.velocity[i], dealt.velocity[i]) << i;
    EXPECT_EQ(shared.pressure[i], dealt.pressure[i]) << i;
    fastest = std::max(fastest, shared.velocity[i].norm());
  }
  EXPECT_GT(fastest, 0.3);  // the column has begun to collapse: the loops had work to share
}

}  // namespace
