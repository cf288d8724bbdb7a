// The whole scene of a case: core's boxes and geometry/'s mesh shapes on one
// lattice (core/scene/lattice_scene.hpp). Solids first (boxes, then meshes), then the
// fluid (boxes, then fluid meshes) where no solid forbids it; then the region of
// interest, if any, drops the wall and dummy particles outside it.
// Surfaces handed over in memory (vtkMPSParticleLayers: a pipeline's polydata)
// go through the same steps as the case's mesh solids, after them.
#pragma once
#include <string>
#include <vector>

#include "model/case_spec.hpp"
#include "triangle_soup.hpp"

namespace mps::geometry {

struct Scene {
  Particles particles;
  std::vector<Vec3> normal;           // outward wall normal per particle (zero where none: fluid, boxes)
  std::vector<std::string> warnings;  // repairs made, fluid regions overlapping solids
};

// A solid whose surface is already triangles in case coordinates (no file, no placement).
struct SurfaceSolid {
  TriangleSoup soup;
  std::string name;     // for messages: "NAME: not closed: ..."
  bool repair = false;  // as ShapeSource::repair
  int wall_layers = 2;  // 1-8
  int dummy_layers = 2; // 0-8
};

// Throws InputError (one line) for l0 <= 0, layer counts out of range, or a
// surface that bounds no volume (SolidShape).
Scene build_scene(const CaseSpec& spec, const std::vector<SurfaceSolid>& surfaces = {});

}  // namespace mps::geometry
