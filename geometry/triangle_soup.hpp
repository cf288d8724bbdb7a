// A triangle surface as plain arrays, the form in which every reader hands a
// shape on (CGAL for STL/OBJ/PLY, gmsh for CAD files and 2D outlines).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "model/particles.hpp"

namespace mps::geometry {

struct TriangleSoup {
  std::vector<Vec3> points;
  std::vector<std::vector<std::size_t>> faces;  // triangles, or polygons that CGAL triangulates
};

}  // namespace mps::geometry
