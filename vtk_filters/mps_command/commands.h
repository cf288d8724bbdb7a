// The subcommands of `mps` (DESIGN.md, command-line contract). Each returns the
// process's exit code: 0 done, 1 the simulation stopped early, 2 bad input.
#pragma once
#include <string>
#include <vector>

int mps_run(const std::vector<std::string>& args);
int mps_list(const std::vector<std::string>& args);
int mps_particles(const std::vector<std::string>& args);
