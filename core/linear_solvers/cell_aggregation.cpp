#include "linear_solvers/cell_aggregation.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

// The bounding box and each row's cell (the divisions) on the threads; the numbering in order of
// first row is sequential and reads only the cells.
Aggregation aggregate_by_cells(const std::vector<Vec3>& position, const std::vector<int>& particle_of_row,
                               double cell_size) {
  Aggregation result;
  const long rows = static_cast<long>(particle_of_row.size());
  result.of_row.resize(particle_of_row.size());
  if (rows == 0) return result;
  double low[3], high[3];
  for (int a = 0; a < 3; ++a) low[a] = high[a] = position[particle_of_row[0]][a];
#pragma omp parallel for schedule(static) reduction(min : low[:3]) reduction(max : high[:3])
  for (long r = 0; r < rows; ++r) {
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], position[particle_of_row[r]][a]);
      high[a] = std::max(high[a], position[particle_of_row[r]][a]);
    }
  }
  // A dense grid over the unknowns' bounding box: the fluid fills a fair part of it, so it is
  // small next to the rows, and a lookup is one index (no hashing).
  long cells[3];
  for (int a = 0; a < 3; ++a) cells[a] = static_cast<long>((high[a] - low[a]) / cell_size) + 1;
  std::vector<int>& cell_of_row = result.of_row;  // the cell first, then its aggregate
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    const Vec3& x = position[particle_of_row[r]];
    long index = 0;
    for (int a = 2; a >= 0; --a) {
      const long c = std::min(cells[a] - 1, static_cast<long>((x[a] - low[a]) / cell_size));
      index = index * cells[a] + c;
    }
    cell_of_row[r] = static_cast<int>(index);
  }
  std::vector<int> number(static_cast<std::size_t>(cells[0] * cells[1] * cells[2]), -1);
  for (long r = 0; r < rows; ++r) {
    int& aggregate = number[cell_of_row[r]];
    if (aggregate < 0) {
      aggregate = result.count++;
      result.point.push_back(position[particle_of_row[r]]);
    }
    result.of_row[r] = aggregate;
  }
  return result;
}

}  // namespace mps
