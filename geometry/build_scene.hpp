// The whole scene of a case: core's boxes and geometry/'s mesh shapes on one
// lattice (core/lattice_scene.hpp). Solids first (boxes, then meshes), then the
// fluid (boxes, then fluid meshes) where no solid forbids it; then the region of
// interest, if any, drops the wall and dummy particles outside it.
#pragma once
#include <string>
#include <vector>

#include "case_spec.hpp"

namespace mps::geometry {

struct Scene {
  Particles particles;
  std::vector<Vec3> normal;           // outward wall normal per particle (zero where none: fluid, boxes)
  std::vector<std::string> warnings;  // repairs made, fluid regions overlapping solids
};

Scene build_scene(const CaseSpec& spec);

}  // namespace mps::geometry
