// gmsh (with OpenCASCADE) turns CAD and 2D outlines into triangles: STEP,
// IGES and BREP solids are surface-meshed; a .geo outline or a polygon is
// meshed as a plane surface (z = 0). Element size: mesh_size, fine enough
// that curved faces stay within a small fraction of l0 of the CAD surface.
#pragma once
#include <string>
#include <vector>

#include "triangle_soup.hpp"

namespace mps::geometry {

TriangleSoup mesh_cad_surfaces(const std::string& path, double mesh_size);
TriangleSoup mesh_outline_file(const std::string& path, double mesh_size);
TriangleSoup mesh_polygon(const std::vector<Vec3>& corners, double mesh_size, const std::string& name);

}  // namespace mps::geometry
