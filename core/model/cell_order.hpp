// The particles sorted by cell for locality (issue 27): particles that are neighbours in space
// become neighbours in memory, so the neighbour search, the operators' pair loops and the rows of
// the pressure equation read the arrays in near sequence instead of jumping across them as the
// flow mixes the particles of the scene's order. The sort is stable (within a cell the current
// order stays), so the order depends only on the state, and a resumed run, which saves the order,
// repeats it. Particles::id keeps each particle's index in the scene as built, for the output.
#pragma once
#include <cstdint>
#include <vector>

#include "model/particles.hpp"

namespace mps {

// A grid of cubes (squares in 2D) of side `side` from `origin`, `cells` of them along each axis.
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double side = 1.0;
  long cells[3] = {1, 1, 1};
  int dimension = 2;
};

// The grid of side `side` over the box [min, max] (the neighbour search's domain box).
CellGrid cell_grid(const Vec3& min, const Vec3& max, double side, int dimension);

// order[k]: the particle (current index) that goes to place k. Sorted by cell, the cells by x, then
// y, then z, the last axis the fastest (columns along the vertical: the order in which the scene
// builder lists its lattice points), ties in current order; lost particles (whose positions may lie
// outside the grid) last. Other orders measured slower (simulation.cpp).
std::vector<std::int32_t> cell_order(const Particles& particles, const CellGrid& grid);

// values[k] becomes values[order[k]] (values of another length, e.g. a field not yet sized, stay).
template <typename T>
void permute(std::vector<T>& values, const std::vector<std::int32_t>& order) {
  if (values.size() != order.size()) return;
  std::vector<T> moved(values.size());
  for (std::size_t k = 0; k < order.size(); ++k) moved[k] = values[static_cast<std::size_t>(order[k])];
  values.swap(moved);
}

// Every per-particle array of `particles`, id included.
void permute(Particles& particles, const std::vector<std::int32_t>& order);

// inverse[id[i]] = i: where the particle of scene index s is now.
std::vector<std::int32_t> place_of_id(const std::vector<std::int32_t>& id);

}  // namespace mps
