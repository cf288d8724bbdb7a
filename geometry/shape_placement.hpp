// Places a shape in the case: x_case = R (scale x_file) + translate, with R
// rotating about x, then y, then z by rotate_deg (ShapeSource, case_spec.hpp).
#pragma once
#include "model/case_spec.hpp"
#include "triangle_soup.hpp"

namespace mps::geometry {

void place(TriangleSoup& soup, const ShapeSource& shape);

}  // namespace mps::geometry
