// A shape's particles on the case's lattice (core/scene/lattice_scene.hpp), by the
// rules the box builder follows, so boxes and meshes agree where they meet:
// inside a solid, points at depth [0, wall l0) from its surface are wall
// particles and the next dummy l0 dummies; fluid keeps out of the solid and at
// least l0/2 from its surface (the gap between a lattice-aligned wall and the
// first fluid row of a box).
#pragma once
#include <map>

#include "scene/lattice_scene.hpp"
#include "solid_shape.hpp"

namespace mps::geometry {

using NormalMap = std::map<LatticeIndex, Vec3>;

// Adds the wall and dummy layers of the solid; their outward normals go to normals.
void add_solid_layers(LatticeScene& scene, const SolidShape& solid, int wall_layers, int dummy_layers,
                      NormalMap& normals);
// Fills the inside of the region with fluid where no solid forbids it; returns
// how many of its lattice points a solid took.
std::size_t add_fluid_fill(LatticeScene& scene, const SolidShape& region, const Vec3& velocity);

}  // namespace mps::geometry
