// Memory, size and step bounds (issue 8): a case whose particle count, memory or step count
// would pass the case's "limits" is refused before a particle is built, with the estimate in the message,
// instead of dying in the allocator (or the machine's swap) an hour later.
#pragma once
#include <string>
#include <vector>

#include "model/case_spec.hpp"

namespace mps {

struct Bounds {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  std::string where;  // "case.json: geometry.solids.0", for messages
};

struct RunEstimate {
  double particles = 0.0;  // an upper estimate: box volumes over l0^d, layers included
  double memory_mb = 0.0;  // particles, neighbour lists, pressure matrix, lattice build, cell grid
  double cells = 0.0;      // of the neighbour search's grid over the domain
};

// From the case's boxes and the placed bounds of its mesh shapes (geometry/ reads those).
// `source` (the case file) names the places in messages.
RunEstimate estimate_run(const CaseSpec& spec, const std::string& source, const std::vector<Bounds>& shapes = {});
// InputError naming the limit (particles, memory, steps), the estimate and how to raise the
// limit; also refuses coordinates too far from the origin for the lattice's integer indices.
void check_run_limits(const CaseSpec& spec, const std::string& source, const std::vector<Bounds>& shapes = {});
// The default of limits.max_memory_mb: 80 % of the machine's memory.
double default_memory_limit_mb();

}  // namespace mps
