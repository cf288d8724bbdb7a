// Aggregates for a two-level solver: the unknowns grouped by the cubic (2D: square) background cell
// of side `cell_size` that holds their particle. A cell of a few l0 holds a fixed number of
// particles at any resolution, which is what keeps a two-level method's iteration count fixed.
#pragma once
#include <vector>

#include "model/particles.hpp"

namespace mps {

struct Aggregation {
  std::vector<int> of_row;  // aggregate of each unknown, 0 .. count - 1, numbered in order of first row
  int count = 0;
  std::vector<Vec3> point;  // of each aggregate: the particle of its first unknown
};

// Row r's unknown belongs to the particle at position[particle_of_row[r]]. Every aggregate gets
// at least one unknown (empty cells get no number).
Aggregation aggregate_by_cells(const std::vector<Vec3>& position, const std::vector<int>& particle_of_row,
                               double cell_size);

}  // namespace mps
