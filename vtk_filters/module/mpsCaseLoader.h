// Building the simulation of a case: the run limits are checked before a
// particle is made, geometry/ builds the scene (boxes and mesh shapes), and the
// Simulation starts at step 0. The mps command and vtkMPSSimulation both build
// cases here, so one request gives the same particles and the same numbers
// through either front end.
#ifndef mpsCaseLoader_h
#define mpsCaseLoader_h

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/case_reader.hpp"
#include "mpsFiltersModule.h"
#include "stepping/simulation.hpp"

struct mpsLoadedCase {
  nlohmann::json Resolved;                      // the case after preset and overrides (for the record)
  std::unique_ptr<mps::Simulation> Simulation;  // at step 0
  std::vector<std::string> Warnings;            // geometry's repairs and overlaps
};

// The Simulation of a parsed case (case_path names it in messages).
// Throws mps::InputError for every problem (limits, shapes).
MPSFILTERS_EXPORT std::unique_ptr<mps::Simulation> mpsBuildSimulation(const mps::CaseSpec& spec,
                                                                      const std::string& case_path,
                                                                      std::vector<std::string>& warnings);

// The request (file, preset, --set overrides) resolved, parsed and built.
MPSFILTERS_EXPORT mpsLoadedCase mpsLoadCase(const mps::CaseRequest& request);

#endif
