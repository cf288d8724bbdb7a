// Box shapes of a case to particles on one lattice of spacing l0 (points at
// (i + 1/2) l0): tank walls and solid blocks give wall layers then dummy
// layers by their depth from the surface, fluid boxes fill what is left.
// Where shapes overlap, wall beats dummy beats fluid.
#pragma once
#include "model/case_spec.hpp"

namespace mps {

Particles build_particles(const CaseSpec& spec);

}  // namespace mps
