// Aggregates for a two-level solver: the unknowns grouped by the cubic (2D: square) background cell
// of side `cell_size` that holds their particle. A cell of a few l0 holds a fixed number of
// particles at any resolution, which is what keeps a two-level method's iteration count fixed.
//
// The aggregates are numbered in a nested-dissection order of their cells (George 1973): the cell
// box is cut in two by its middle layer of cells across its longest side, each half numbered so in
// turn, the layer after both. A cell couples only to the cells around it, so the layer separates
// the halves, and the coarse matrix in this order has a Cholesky factor with little fill (a 2D
// grid's n log n): the factorisation needs no fill-reducing ordering of its own, which took 60 % of
// the coarse setup on the dam break (Eigen's AMD, a serial step every time the pressure is solved).
#pragma once
#include <vector>

#include "particles.hpp"

namespace mps {

struct Aggregation {
  std::vector<int> of_row;  // aggregate of each unknown, 0 .. count - 1, in nested-dissection order
  int count = 0;
};

// Row r's unknown belongs to the particle at position[particle_of_row[r]]. Every aggregate gets
// at least one unknown (empty cells get no number).
Aggregation aggregate_by_cells(const std::vector<Vec3>& position, const std::vector<int>& particle_of_row,
                               double cell_size);

}  // namespace mps
