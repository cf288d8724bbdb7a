// Combinations of solver settings that make no sense are refused with a line saying why;
// the meaningful ones are read. Every catalogue name of each category can be chosen.
#include <gtest/gtest.h>

#include "io/case_reader.hpp"
#include "model/errors.hpp"
#include "stepping/catalogue.hpp"

namespace {

nlohmann::json tank_case() {
  return nlohmann::json::parse(R"({
    "dimension": 2, "l0": 0.05,
    "time": {"dt": 0.001, "end": 0.01},
    "geometry": {"tanks": [{"min": [0, 0], "max": [1, 1]}], "fluid_boxes": [{"min": [0, 0], "max": [0.5, 0.5]}]}
  })");
}

std::string error_of(const nlohmann::json& solver) {
  auto c = tank_case();
  c["solver"] = solver;
  try {
    mps::parse_case(c, "case.json");
  } catch (const mps::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SolverCombinations, EosRefusesALinearSolverSetting) {
  const auto why = error_of({{"pressure", "eos"}, {"linear_solver", {{"tolerance", 1e-6}}}});
  EXPECT_NE(why.find("solver.linear_solver"), std::string::npos) << why;
  EXPECT_NE(why.find("'eos' does not use it"), std::string::npos) << why;
}

TEST(SolverCombinations, EosRefusesThePndRelaxationAndCompressibility) {
  EXPECT_NE(error_of({{"pressure", "eos"}, {"relaxation", 0.5}}).find("solver.relaxation"), std::string::npos);
  EXPECT_NE(error_of({{"pressure", "eos"}, {"compressibility", 1e-9}}).find("solver.compressibility"),
            std::string::npos);
}

TEST(SolverCombinations, GammaIsRefusedWhenNegativeOrNotBelowOneForMixed) {
  EXPECT_NE(error_of({{"pressure", "mixed"}, {"gamma", -0.1}}).find("solver.gamma"), std::string::npos);
  const auto why = error_of({{"pressure", "mixed"}, {"gamma", 1.0}});
  EXPECT_NE(why.find("must be below 1"), std::string::npos) << why;
  EXPECT_EQ(error_of({{"pressure", "mixed"}, {"gamma", 0.05}}), "");
  EXPECT_EQ(error_of({{"pressure", "divergence"}, {"gamma", 0.02}}), "");
}

TEST(SolverCombinations, OptionsOfOtherFormulationsAreRefused) {
  EXPECT_NE(error_of({{"pressure", "pnd"}, {"sound_speed", 30}}).find("solver.sound_speed"), std::string::npos);
  EXPECT_NE(error_of({{"pressure", "pnd"}, {"gamma", 0.01}}).find("solver.gamma"), std::string::npos);
  EXPECT_EQ(error_of({{"pressure", "eos"}, {"sound_speed", 30}}), "");
}

TEST(SolverCombinations, EveryCatalogueNameBuildsItsModelsInTwoAndThreeDimensions) {
  for (const char* category : {"kernel", "gradient", "laplacian", "pressure", "lambda", "turbulence"}) {
    const auto names = mps::catalogue_names(category);
    ASSERT_FALSE(names.empty()) << category;
    for (const auto& name : names) {
      mps::SolverSpec spec;
      auto c = tank_case();
      c["solver"][category] = name;
      ASSERT_NO_THROW(spec = mps::parse_case(c, "case.json").solver) << category << " " << name;
      for (int d : {2, 3}) {
        const auto models = mps::make_models(spec, 0.01, d);
        EXPECT_TRUE(models.kernel && models.gradient && models.laplacian && models.pressure) << name;
      }
    }
  }
}

TEST(SolverCombinations, DivergenceFormulationsStayAtTheStartPositions) {
  // Eqs. 27-28 are solved at r^n with one neighbour search (review Fig. 2); eqs. 25, 26, 29 at r*.
  for (const auto& [name, at_predicted] : std::vector<std::pair<std::string, bool>>{
           {"pnd", true}, {"pnd_highorder", true}, {"divergence", false}, {"mixed", false}, {"eos", true}}) {
    mps::SolverSpec spec;
    spec.pressure = name;
    EXPECT_EQ(mps::make_models(spec, 0.01, 2).pressure->evaluates_at_predicted_positions(), at_predicted) << name;
  }
}

}  // namespace
