// The case reader refuses what it does not know, naming the key and the choices.
#include <gtest/gtest.h>

#include <fstream>

#include "io/case_reader.hpp"
#include "model/errors.hpp"
#include "stepping/catalogue.hpp"

namespace {

nlohmann::json minimal_case() {
  return nlohmann::json::parse(R"({
    "dimension": 2, "l0": 0.05,
    "time": {"dt": 0.001, "end": 0.01},
    "geometry": {"tanks": [{"min": [0, 0], "max": [1, 1]}], "fluid_boxes": [{"min": [0, 0], "max": [0.5, 0.5]}]}
  })");
}

std::string error_of(const nlohmann::json& document) {
  try {
    mps::parse_case(document, "case.json");
  } catch (const mps::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseReader, ReadsAMinimalCaseWithDefaults) {
  const mps::CaseSpec spec = mps::parse_case(minimal_case(), "case.json");
  EXPECT_EQ(spec.dimension, 2);
  EXPECT_DOUBLE_EQ(spec.l0, 0.05);
  EXPECT_EQ(spec.solver.pressure, "pnd");
  EXPECT_DOUBLE_EQ(spec.physics.gravity.y(), -9.81);
  ASSERT_EQ(spec.tanks.size(), 1u);
}

TEST(CaseReader, RefusesAnUnknownKeyNamingItsPath) {
  auto c = minimal_case();
  c["time"]["ennd"] = 1.0;
  EXPECT_EQ(error_of(c), "case.json: time.ennd: unknown key (not part of the case format; check its spelling)");
}

TEST(CaseReader, RefusesAnUnknownNameListingTheValidOnes) {
  auto c = minimal_case();
  c["solver"]["gradient"] = "steepest";
  const std::string message = error_of(c);
  EXPECT_NE(message.find("solver.gradient: unknown name 'steepest' (valid: "), std::string::npos) << message;
  EXPECT_NE(message.find("pmin"), std::string::npos) << message;
}

// The catalogue's list of categories is the reader's: each category's choice is read from its
// key (solver.linear_solver.name among them) into the SolverSpec member the catalogue names.
TEST(CaseReader, ReadsEveryCatalogueCategoryFromItsKey) {
  for (const auto& category : mps::catalogue()) {
    const std::string name = category.entries.back().name;
    ASSERT_NE(name, category.chosen(mps::SolverSpec{})) << category.key << ": the test needs a name not the default";
    auto c = minimal_case();
    nlohmann::json* at = &c;
    std::string key = category.key;
    for (std::size_t dot; (dot = key.find('.')) != std::string::npos; key.erase(0, dot + 1)) {
      at = &(*at)[key.substr(0, dot)];
    }
    (*at)[key] = name;
    EXPECT_EQ(category.chosen(mps::parse_case(c, "case.json").solver), name) << category.key;
  }
}

// probes[].kind (probes/probe_kinds.hpp): a water_height gauge takes its vertical from gravity and
// the case's l0; a wall_pressure probe's fields on it, or an unknown kind, are refused by name.
TEST(CaseReader, ReadsAWaterHeightProbeWithGravitysVertical) {
  auto c = minimal_case();
  c["physics"]["gravity"] = {9.81, 0.0};
  c["probes"] = nlohmann::json::parse(R"([{"name": "H", "kind": "water_height", "position": [0.3, 0.0]},
                                          {"name": "P", "position": [0.3, 0.0]}])");
  const mps::CaseSpec spec = mps::parse_case(c, "case.json");
  ASSERT_EQ(spec.probes.size(), 2u);
  EXPECT_EQ(spec.probes[0].kind, mps::ProbeKind::water_height);
  EXPECT_EQ(spec.probes[0].up, mps::Vec3(-1.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(spec.probes[0].spacing, 0.05);
  EXPECT_EQ(spec.probes[1].kind, mps::ProbeKind::wall_pressure);
}

TEST(CaseReader, RefusesAWallPressureFieldOnAWaterHeightProbe) {
  auto c = minimal_case();
  c["probes"] = nlohmann::json::parse(R"([{"name": "H", "kind": "water_height", "position": [0.3, 0.0],
                                           "sensor_radius": 0.01}])");
  EXPECT_EQ(error_of(c), "case.json: probes.0.sensor_radius: is a wall_pressure probe's field; a water_height probe "
                         "takes name, kind and position");
}

TEST(CaseReader, RefusesAnUnknownProbeKindListingTheKinds) {
  auto c = minimal_case();
  c["probes"] = nlohmann::json::parse(R"([{"name": "H", "kind": "wave", "position": [0.3, 0.0]}])");
  const std::string message = error_of(c);
  EXPECT_NE(message.find("probes.0.kind: unknown name 'wave' (valid: wall_pressure, water_height)"), std::string::npos)
      << message;
}

TEST(CaseReader, RefusesAWaterHeightProbeWithoutGravity) {
  auto c = minimal_case();
  c["physics"]["gravity"] = {0.0, 0.0};
  c["probes"] = nlohmann::json::parse(R"([{"name": "H", "kind": "water_height", "position": [0.3, 0.0]}])");
  EXPECT_NE(error_of(c).find("probes.0.kind: water_height needs a nonzero physics.gravity"), std::string::npos)
      << error_of(c);
}

TEST(CaseReader, RefusesANegativeSpacing) {
  auto c = minimal_case();
  c["l0"] = -0.01;
  const std::string message = error_of(c);
  EXPECT_NE(message.find("case.json: l0: -0.01 is out of range (must be > 0"), std::string::npos) << message;
}

TEST(CaseReader, ReadsTheGravityRampTimeAndRefusesANegativeOne) {
  auto c = minimal_case();
  EXPECT_DOUBLE_EQ(mps::parse_case(c, "case.json").physics.gravity_ramp_time, 0.0);  // default: at once
  c["physics"]["gravity_ramp_time"] = 0.5;
  EXPECT_DOUBLE_EQ(mps::parse_case(c, "case.json").physics.gravity_ramp_time, 0.5);
  c["physics"]["gravity_ramp_time"] = -1.0;
  const std::string message = error_of(c);
  EXPECT_NE(message.find("case.json: physics.gravity_ramp_time: -1.0 is out of range (must be >= 0"), std::string::npos)
      << message;
}

TEST(CaseReader, ReadsTheReorderIntervalAndRefusesANegativeOne) {
  auto c = minimal_case();
  EXPECT_EQ(mps::parse_case(c, "case.json").solver.reorder_interval, 0);  // default: never
  c["solver"]["reorder_interval"] = 50;
  EXPECT_EQ(mps::parse_case(c, "case.json").solver.reorder_interval, 50);
  c["solver"]["reorder_interval"] = -1;
  const std::string message = error_of(c);
  EXPECT_NE(message.find("case.json: solver.reorder_interval: -1 is out of range (allowed 0 to 1000000000)"),
            std::string::npos)
      << message;
}

TEST(CaseReader, RefusesVectorsOfTheWrongDimension) {
  auto c = minimal_case();
  c["geometry"]["fluid_boxes"][0]["min"] = {0, 0, 0};
  EXPECT_NE(error_of(c).find("geometry.fluid_boxes.0.min"), std::string::npos);
}

class CaseFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = ::testing::TempDir() + "/case_reader_test.json";
    std::ofstream(path_) << minimal_case().dump();
  }
  std::string path_;
};

TEST_F(CaseFile, SetOverridesADottedKey) {
  const mps::CaseSpec spec = mps::read_case({path_, "", {"time.end=0.5", "solver.linear_solver.name=cholmod"}});
  EXPECT_DOUBLE_EQ(spec.time.end, 0.5);
  EXPECT_EQ(spec.solver.linear_solver.name, "cholmod");
}

TEST_F(CaseFile, SetOnAnUnknownPathIsAnError) {
  EXPECT_THROW(mps::read_case({path_, "", {"time.ennd=0.5"}}), mps::InputError);
  EXPECT_THROW(mps::read_case({path_, "", {"geometry.fluid_boxes.3.min=[0,0]"}}), mps::InputError);
}

TEST_F(CaseFile, APresetSetsTheSolver) {
  const mps::CaseSpec spec = mps::read_case({path_, "paper-original", {}});
  EXPECT_EQ(spec.solver.gradient, "sanchez_mondragon");
  EXPECT_EQ(spec.solver.lambda, "corrected");
  EXPECT_EQ(spec.solver.collision, "koshizuka");  // every category the preset depends on
  EXPECT_DOUBLE_EQ(spec.time.dt, mps::read_case({path_, "", {}}).time.dt);  // the case's dt stays
  EXPECT_THROW(mps::read_case({path_, "paper-nothing", {}}), mps::InputError);
}

TEST(CaseReaderFile, AMissingFileIsAnInputError) {
  EXPECT_THROW(mps::read_case({"/nonexistent/case.json", "", {}}), mps::InputError);
}

}  // namespace
