// A run's checkpoint file: the solver's state (SimulationState, everything the next step
// reads) and an opaque text of the front end (the run folder's frame list, the probe
// sampler's position, ...), in one BinaryRecord so that both always belong together.
#pragma once
#include <string>

#include "stepping/simulation.hpp"

namespace mps {

struct Checkpoint {
  SimulationState simulation;
  std::string front_end;  // the front end's own record (JSON for the mps command)
};

// Replaces the file at `path` whole or not at all (std::runtime_error when it cannot).
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);
// InputError naming the file and the problem when it is missing, damaged or of another version.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace mps
