// A shape entry of the case (file or 2D polygon, with its placement) as a
// checked SolidShape: read, placed, and in 2D extruded to a prism.
#pragma once
#include <string>
#include <vector>

#include "model/case_spec.hpp"
#include "solid_shape.hpp"

namespace mps::geometry {

// deepest: the largest depth that will be asked of the shape (2D prisms reach beyond it).
SolidShape load_shape(const ShapeSource& shape, double l0, int dimension, double deepest,
                      std::vector<std::string>& warnings);

}  // namespace mps::geometry
