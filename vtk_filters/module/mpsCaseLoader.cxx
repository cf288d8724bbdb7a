#include "mpsCaseLoader.h"

#include "build_scene.hpp"
#include "io/run_limits.hpp"
#include "shape_bounds.hpp"

std::unique_ptr<mps::Simulation> mpsBuildSimulation(const mps::CaseSpec& spec, const std::string& case_path,
                                                    std::vector<std::string>& warnings) {
  mps::check_run_limits(spec, case_path, mps::geometry::shape_bounds(spec));  // before a particle is built
  mps::geometry::Scene scene = mps::geometry::build_scene(spec);
  warnings.insert(warnings.end(), scene.warnings.begin(), scene.warnings.end());
  return std::make_unique<mps::Simulation>(spec, std::move(scene.particles));
}

mpsLoadedCase mpsLoadCase(const mps::CaseRequest& request) {
  mpsLoadedCase loaded;
  loaded.Resolved = mps::resolve_case_json(request);
  const mps::CaseSpec spec = mps::parse_case(loaded.Resolved, request.path);
  loaded.Simulation = mpsBuildSimulation(spec, request.path, loaded.Warnings);
  return loaded;
}
