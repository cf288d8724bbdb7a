// A case whose dt breaks the Courant, viscous or acoustic bound (EQUATIONS.md D) is warned about
// before it runs, one line per bound naming time.dt; a dt inside all three gives no warning. A preset
// keeps the case's dt and warns above its own measured limit.
#include <gtest/gtest.h>

#include <fstream>

#include "io/case_reader.hpp"
#include "stepping/simulation.hpp"

namespace {

// A 0.5 m deep column: u_max ~ sqrt(2 g H) = 3.1 m/s, so at l0 = 0.05 m the Courant bound
// (C = 0.3) is dt <= 4.8 ms.
nlohmann::json column_case(double dt) {
  auto c = nlohmann::json::parse(R"({
    "dimension": 2, "l0": 0.05,
    "time": {"end": 0.01},
    "geometry": {"tanks": [{"min": [0, 0], "max": [1, 1]}], "fluid_boxes": [{"min": [0, 0], "max": [0.5, 0.5]}]}
  })");
  c["time"]["dt"] = dt;
  return c;
}

std::vector<std::string> warnings_of(const nlohmann::json& c) {
  return mps::Simulation(mps::parse_case(c, "case.json")).warnings();
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& line : lines) {
    if (line.find("time.dt") != std::string::npos && line.find(what) != std::string::npos) return true;
  }
  return false;
}

TEST(TimeStepWarnings, NoneForADtWithinAllBounds) { EXPECT_TRUE(warnings_of(column_case(0.001)).empty()); }

TEST(TimeStepWarnings, CourantBoundIsWarnedAbout) {
  const auto lines = warnings_of(column_case(0.008));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(mentions(lines, "Courant number")) << lines[0];
}

TEST(TimeStepWarnings, ViscousBoundIsWarnedAbout) {
  auto c = column_case(0.001);
  c["physics"]["viscosity"] = 10.0;  // nu dt = 0.01 m2, far above lambda/(2d) ~ 1e-3 m2
  EXPECT_TRUE(mentions(warnings_of(c), "viscous bound"));
}

TEST(TimeStepWarnings, AcousticBoundIsWarnedAboutForTheEquationOfState) {
  auto c = column_case(0.001);
  c["solver"] = {{"pressure", "eos"}, {"sound_speed", 40.0}};  // c0 dt / l0 = 0.8
  EXPECT_TRUE(mentions(warnings_of(c), "acoustic"));
  c["solver"]["sound_speed"] = 10.0;  // 0.2
  EXPECT_FALSE(mentions(warnings_of(c), "acoustic"));
}

TEST(TimeStepWarnings, ImplicitPressureHasNoAcousticBound) {
  EXPECT_FALSE(mentions(warnings_of(column_case(0.004)), "acoustic"));
}

// The column case run with a preset, through the case file and --preset as `mps run` reads it.
mps::CaseSpec with_preset(double dt, const std::string& preset) {
  const std::string path = ::testing::TempDir() + "/time_step_warnings_" + preset + ".json";
  std::ofstream(path) << column_case(dt).dump();
  mps::CaseRequest request;
  request.path = path;
  request.preset = preset;
  return mps::read_case(request);
}

TEST(TimeStepWarnings, APresetKeepsTheCasesDt) {
  for (const char* preset : {"paper-original", "paper-divergence", "paper-wc", "accurate"}) {
    EXPECT_EQ(with_preset(0.0021, preset).time.dt, 0.0021) << preset;
  }
}

// paper-divergence's largest stable C is 1.083 (docs/stability.md): the column's C = 3.13 dt / 0.05 is
// 1.00 at dt = 16 ms (above the generic 0.3 only) and 1.25 at 20 ms (above both).
TEST(TimeStepWarnings, APresetWarnsAboveItsMeasuredStabilityLimit) {
  const auto warnings_with_preset = [](double dt) {
    return mps::Simulation(with_preset(dt, "paper-divergence")).warnings();
  };
  EXPECT_FALSE(mentions(warnings_with_preset(0.016), "preset paper-divergence"));
  const auto lines = warnings_with_preset(0.020);
  ASSERT_EQ(lines.size(), 1u);  // one line a bound: the preset's limit is said on the Courant line
  EXPECT_TRUE(mentions(lines, "preset paper-divergence")) << lines[0];
}

}  // namespace
