#include "cell_aggregation.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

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
  // A dense grid over the unknowns' bounding box: the fluid fills a fair part of it, so it is
  // small next to the rows, and a lookup is one index (no hashing).
  long cells[3];
  for (int a = 0; a < 3; ++a) cells[a] = static_cast<long>((high[a] - low[a]) / cell_size) + 1;
  std::vector<int> number(static_cast<std::size_t>(cells[0] * cells[1] * cells[2]), -1);
  for (std::size_t r = 0; r < particle_of_row.size(); ++r) {
    const Vec3& x = position[particle_of_row[r]];
    long index = 0;
    for (int a = 2; a >= 0; --a) {
      const long c = std::min(cells[a] - 1, static_cast<long>((x[a] - low[a]) / cell_size));
      index = index * cells[a] + c;
    }
    if (number[index] < 0) {
      number[index] = result.count++;
      result.point.push_back(x);
    }
    result.of_row[r] = number[index];
  }
  return result;
}

}  // namespace mps
