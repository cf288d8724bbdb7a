#include "cell_aggregation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mps {

namespace {

constexpr int kOccupied = -2;  // a cell that holds unknowns but has no number yet
constexpr long kLeafCells = 8;  // boxes this small are numbered cell by cell (their fill is small)

// The dense grid of cells over the unknowns' bounding box: the fluid fills a fair part of it, so
// it is small next to the rows, and a lookup is one index (no hashing).
struct CellGrid {
  std::array<long, 3> cells{};
  std::vector<int> number;  // -1: empty, kOccupied, then the aggregate's number
  long index(const std::array<long, 3>& c) const { return (c[2] * cells[1] + c[1]) * cells[0] + c[0]; }
};

struct Box {
  std::array<long, 3> low, high;  // cells low[a] .. high[a] - 1 along axis a
  long volume() const { return (high[0] - low[0]) * (high[1] - low[1]) * (high[2] - low[2]); }
};

// The occupied cells of the box, in grid order, get the next numbers.
void number_cells(CellGrid& grid, const Box& box, int& next) {
  std::array<long, 3> c{};
  for (c[2] = box.low[2]; c[2] < box.high[2]; ++c[2]) {
    for (c[1] = box.low[1]; c[1] < box.high[1]; ++c[1]) {
      for (c[0] = box.low[0]; c[0] < box.high[0]; ++c[0]) {
        int& n = grid.number[grid.index(c)];
        if (n == kOccupied) n = next++;
      }
    }
  }
}

// Nested dissection (header): the two halves, then the middle layer that separates them.
void dissect(CellGrid& grid, const Box& box, int& next) {
  int axis = 0;
  for (int a = 1; a < 3; ++a) {
    if (box.high[a] - box.low[a] > box.high[axis] - box.low[axis]) axis = a;
  }
  if (box.volume() <= kLeafCells) {  // else the longest side has 3 cells or more
    number_cells(grid, box, next);
    return;
  }
  const long middle = (box.low[axis] + box.high[axis]) / 2;
  Box lower = box, upper = box, layer = box;
  lower.high[axis] = middle;
  upper.low[axis] = middle + 1;
  layer.low[axis] = middle;
  layer.high[axis] = middle + 1;
  dissect(grid, lower, next);
  dissect(grid, upper, next);
  number_cells(grid, layer, next);
}

}  // namespace

Aggregation aggregate_by_cells(const std::vector<Vec3>& position, const std::vector<int>& particle_of_row,
                               double cell_size) {
  Aggregation result;
  result.of_row.resize(particle_of_row.size());
  if (particle_of_row.empty()) return result;
  Vec3 low = position[particle_of_row[0]];
  Vec3 high = low;
  for (const int i : particle_of_row) {
    low = low.cwiseMin(position[i]);
    high = high.cwiseMax(position[i]);
  }
  CellGrid grid;
  for (int a = 0; a < 3; ++a) grid.cells[a] = static_cast<long>((high[a] - low[a]) / cell_size) + 1;
  grid.number.assign(static_cast<std::size_t>(grid.cells[0] * grid.cells[1] * grid.cells[2]), -1);
  const auto cell_of_row = [&](std::size_t r) {
    const Vec3& x = position[particle_of_row[r]];
    std::array<long, 3> c{};
    for (int a = 0; a < 3; ++a) c[a] = std::min(grid.cells[a] - 1, static_cast<long>((x[a] - low[a]) / cell_size));
    return grid.index(c);
  };
  for (std::size_t r = 0; r < particle_of_row.size(); ++r) grid.number[cell_of_row(r)] = kOccupied;
  dissect(grid, Box{{0, 0, 0}, grid.cells}, result.count);
  for (std::size_t r = 0; r < particle_of_row.size(); ++r) result.of_row[r] = grid.number[cell_of_row(r)];
  return result;
}

}  // namespace mps
