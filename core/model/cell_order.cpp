#include "model/cell_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace mps {

namespace {

// The cell of x along each axis, clamped into the grid (a particle on its edge stays in).
void cell_coordinates(const CellGrid& grid, const Vec3& x, long c[3]) {
  for (int a = 0; a < 3; ++a) {
    c[a] = 0;
    if (a >= grid.dimension) continue;
    double at = std::floor((x[a] - grid.origin[a]) / grid.side);
    if (!(at > 0.0)) at = 0.0;  // NaN too: never cast
    c[a] = static_cast<long>(std::min(at, static_cast<double>(grid.cells[a] - 1)));
  }
}

std::uint64_t cell_key(const CellGrid& grid, const Vec3& x) {
  long c[3];
  cell_coordinates(grid, x, c);
  return static_cast<std::uint64_t>((c[0] * grid.cells[1] + c[1]) * grid.cells[2] + c[2]);
}

}  // namespace

CellGrid cell_grid(const Vec3& min, const Vec3& max, double side, int dimension) {
  CellGrid grid;
  grid.origin = min;
  grid.side = side;
  grid.dimension = dimension;
  for (int a = 0; a < dimension; ++a) {
    grid.cells[a] = std::max(1L, static_cast<long>(std::ceil((max[a] - min[a]) / side)));
  }
  return grid;
}

std::vector<std::int32_t> cell_order(const Particles& particles, const CellGrid& grid) {
  const long n = static_cast<long>(particles.size());
  // (key, current index): sorting the pairs breaks ties by index, so the sort is stable.
  std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const bool lost = particles.type[i] == ParticleType::lost;
    const std::uint64_t key =
        lost ? std::numeric_limits<std::uint64_t>::max() : cell_key(grid, particles.position[i]);
    keyed[i] = {key, static_cast<std::int32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::int32_t> order(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
  return order;
}

void permute(Particles& particles, const std::vector<std::int32_t>& order) {
  permute(particles.position, order);
  permute(particles.velocity, order);
  permute(particles.pressure, order);
  permute(particles.number_density, order);
  permute(particles.type, order);
  permute(particles.free_surface, order);
  permute(particles.id, order);
}

std::vector<std::int32_t> place_of_id(const std::vector<std::int32_t>& id) {
  std::vector<std::int32_t> place(id.size());
  for (std::size_t i = 0; i < id.size(); ++i) place[static_cast<std::size_t>(id[i])] = static_cast<std::int32_t>(i);
  return place;
}

}  // namespace mps
