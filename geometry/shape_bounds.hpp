// The placed bounding boxes of a case's mesh shapes, for the run limits (core/io/run_limits.hpp)
// to estimate the particle count before any lattice point is made. The files are read (and
// refused when hostile) here, once more than the scene build reads them.
#pragma once
#include <vector>

#include "io/run_limits.hpp"
#include "model/case_spec.hpp"

namespace mps::geometry {

std::vector<Bounds> shape_bounds(const CaseSpec& spec);

}  // namespace mps::geometry
