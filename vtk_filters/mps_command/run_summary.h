// summary.json of a run (DESIGN.md contract): status, particles by type, steps,
// times by phase, particle-steps per second, Courant number, solver iterations, the solves that
// missed their tolerance (unconverged_solves, worst_unconverged_solve) and the warnings.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "stepping/simulation.hpp"

nlohmann::json run_summary(const mps::Simulation& simulation, const std::string& status, double wall_time_s,
                           double output_s);
