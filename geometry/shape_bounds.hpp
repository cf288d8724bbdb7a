// The placed bounding boxes of a case's mesh shapes, for the run limits (core/io/run_limits.hpp)
// to estimate the particle count before any lattice point is made. The files are read (and
// refused when hostile) here, once more than the scene build reads them.
#pragma once
#include <vector>

#include "model/case_spec.hpp"
#include "io/run_limits.hpp"

namespace mps::geometry {

std::vector<Bounds> shape_bounds(const CaseSpec& spec);

}  // namespace mps::geometry
