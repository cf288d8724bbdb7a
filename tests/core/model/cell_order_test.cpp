// The reordering by cell (issue 27, core/model/cell_order.hpp): the order is a permutation that
// sorts the particles by cell, ties in their current order, lost ones last; permute() carries every
// per-particle array with it, and id maps each particle back to its place in the scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "model/cell_order.hpp"
#include "probes/probes.hpp"

namespace {

// 600 particles scattered over [0, 1] x [0, 0.5] (2D) or a 0.5 high box (3D), each array holding
// values of its own so that a field left behind shows; every tenth particle lost (placed outside
// the box, as a lost particle may be), a row of walls along the floor.
mps::Particles scattered(int dimension, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  mps::Particles p;
  p.dimension = dimension;
  for (int i = 0; i < 600; ++i) {
    mps::Vec3 x(unit(random), 0.5 * unit(random), dimension == 3 ? 0.5 * unit(random) : 0.0);
    mps::ParticleType type = mps::ParticleType::fluid;
    if (i % 10 == 3) {
      type = mps::ParticleType::lost;
      x[0] += 5.0;
    } else if (i < 50) {
      type = i % 2 ? mps::ParticleType::wall : mps::ParticleType::dummy;
    }
    p.add(x, mps::Vec3(i, -i, 2.0 * i), type);
    p.pressure.back() = 10.0 * i;
    p.number_density.back() = 0.5 * i;
    p.free_surface.back() = static_cast<std::uint8_t>(i % 2);
  }
  // Some exact repeats of a position: ties in a cell, which must keep their order.
  for (int i = 100; i < 110; ++i) p.position[i] = p.position[99];
  p.number_in_scene_order();
  return p;
}

mps::CellGrid grid_of(int dimension) {
  return mps::cell_grid(mps::Vec3::Zero(), mps::Vec3(1.0, 0.5, 0.5), 0.07, dimension);
}

long column_cell(const mps::CellGrid& g, const mps::Vec3& x) {
  long c[3] = {0, 0, 0};
  for (int a = 0; a < g.dimension; ++a) c[a] = std::min(g.cells[a] - 1, static_cast<long>(std::floor(x[a] / g.side)));
  return (c[0] * g.cells[1] + c[1]) * g.cells[2] + c[2];
}

bool is_permutation_of_indices(const std::vector<std::int32_t>& order, std::size_t n) {
  std::vector<std::int32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.size() != n) return false;
  for (std::size_t k = 0; k < n; ++k) {
    if (sorted[k] != static_cast<std::int32_t>(k)) return false;
  }
  return true;
}

class CellOrder : public ::testing::TestWithParam<int> {};

TEST_P(CellOrder, SortsByCellInColumnsWithTiesInCurrentOrderAndLostParticlesLast) {
  const int d = GetParam();
  const mps::Particles p = scattered(d, 7);
  const mps::CellGrid g = grid_of(d);
  const std::vector<std::int32_t> order = mps::cell_order(p, g);
  ASSERT_TRUE(is_permutation_of_indices(order, p.size()));
  for (std::size_t k = 1; k < order.size(); ++k) {
    const std::size_t a = order[k - 1], b = order[k];
    const bool lost_a = p.type[a] == mps::ParticleType::lost, lost_b = p.type[b] == mps::ParticleType::lost;
    ASSERT_FALSE(lost_a && !lost_b) << "a lost particle before one that is not, at " << k;
    const long cell_a = lost_a ? -1 : column_cell(g, p.position[a]);
    const long cell_b = lost_b ? -1 : column_cell(g, p.position[b]);
    if (!lost_a && !lost_b) ASSERT_LE(cell_a, cell_b) << "at " << k;
    if (lost_a == lost_b && cell_a == cell_b) ASSERT_LT(a, b) << "a tie out of its current order at " << k;
  }
}

TEST_P(CellOrder, PermuteCarriesEveryFieldAndIdMapsBack) {
  const int d = GetParam();
  const mps::Particles before = scattered(d, 3);
  mps::Particles p = before;
  const std::vector<std::int32_t> order = mps::cell_order(p, grid_of(d));
  mps::permute(p, order);
  ASSERT_EQ(p.size(), before.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t from = order[k];
    EXPECT_EQ(p.id[k], before.id[from]);
    EXPECT_EQ(p.position[k], before.position[from]);
    EXPECT_EQ(p.velocity[k], before.velocity[from]);
    EXPECT_EQ(p.pressure[k], before.pressure[from]);
    EXPECT_EQ(p.number_density[k], before.number_density[from]);
    EXPECT_EQ(p.type[k], before.type[from]);
    EXPECT_EQ(p.free_surface[k], before.free_surface[from]);
  }
  // Twice reordered (on a grid of another side): the particle of scene index s is at
  // place_of_id(id)[s], with all its values.
  mps::permute(p, mps::cell_order(p, mps::cell_grid(mps::Vec3::Zero(), mps::Vec3(1.0, 0.5, 0.5), 0.03, d)));
  const std::vector<std::int32_t> place = mps::place_of_id(p.id);
  for (std::size_t s = 0; s < before.size(); ++s) {
    const std::size_t now = place[s];
    EXPECT_EQ(p.id[now], static_cast<std::int32_t>(s));
    EXPECT_EQ(p.position[now], before.position[s]);
    EXPECT_EQ(p.velocity[now], before.velocity[s]);
    EXPECT_EQ(p.pressure[now], before.pressure[s]);
  }
}

TEST_P(CellOrder, ProbesFollowTheirWallParticles) {
  const int d = GetParam();
  mps::Particles p = scattered(d, 5);
  std::vector<mps::ProbeSpec> specs(2);
  specs[0].name = "a";
  specs[0].position = p.position[1];  // a wall particle
  specs[1].name = "b";
  specs[1].position = p.position[21];
  specs[1].sensor_radius = 0.05;
  specs[1].normal = d == 3 ? mps::Vec3(0, 0, 1) : mps::Vec3(0, 1, 0);
  mps::ProbeSet probes(specs, p, 1.0);
  const std::vector<double> read_before = probes.read(p);
  mps::permute(p, mps::cell_order(p, grid_of(d)));
  probes.follow(p);
  EXPECT_EQ(probes.read(p), read_before);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, CellOrder, ::testing::Values(2, 3));

}  // namespace
