// Box shapes of a case to particles on one lattice of spacing l0 (points at
// (i + 1/2) l0): tank walls and solid blocks give wall layers then dummy
// layers by their depth from the surface, fluid boxes fill what is left.
// Where shapes overlap, wall beats dummy beats fluid.
#pragma once
#include "model/case_spec.hpp"

namespace mps {

Particles build_particles(const CaseSpec& spec);

// InputError when the case has tanks and fluid particles lie outside every one of them (inside no
// tank's box, nor above an open top): that fluid falls out of the scene and is lost, and its weight is
// missing from the tank, so it is a mistake in the case (a box in the wrong place or units), refused.
// A case without tanks (its container a mesh or solid boxes) is not checked. `source` names the case.
void check_fluid_inside_tanks(const CaseSpec& spec, const Particles& particles, const std::string& source);

}  // namespace mps
