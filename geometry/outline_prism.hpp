// A 2D outline (triangles in the plane z = 0) as a closed 3D prism reaching
// half_height above and below that plane. On z = 0, inside/outside and the
// distance to the prism's sides are those of the outline, as long as
// half_height exceeds every depth asked for: so 2D shapes go through the same
// CGAL queries as 3D ones.
#pragma once
#include "triangle_soup.hpp"

namespace mps::geometry {

TriangleSoup outline_prism(const TriangleSoup& outline, double half_height);

}  // namespace mps::geometry
