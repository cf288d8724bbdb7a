// Reads a shape file into triangles, chosen by its extension: STL, OBJ, PLY
// and OFF with CGAL; STEP, IGES and BREP through gmsh's OpenCASCADE, meshed
// with elements of mesh_size; in 2D a gmsh .geo outline (plane surfaces, z = 0).
#pragma once
#include <string>

#include "triangle_soup.hpp"

namespace mps::geometry {

TriangleSoup read_shape_file(const std::string& path, double mesh_size, int dimension);

}  // namespace mps::geometry
