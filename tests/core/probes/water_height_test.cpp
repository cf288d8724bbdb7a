// The water-height gauge (probes/water_height.hpp): a still tank reads its depth, a dry gauge 0,
// spray above an air gap is not water, and "up" is against gravity whatever axis that is.
#include <gtest/gtest.h>

#include "probes/probes.hpp"
#include "probes/water_height.hpp"

namespace {

constexpr double kL0 = 0.02;

// A still tank on the lattice: fluid of depth `depth` over [0, length] (x, and y in 3D), the
// particles at cell centres ((i + 1/2) l0), a wall layer under the floor (z = 0, or y = 0 in 2D).
// `vertical` is the axis the depth runs along (the one against gravity).
mps::Particles still_tank(int dimension, double length, double depth, int vertical) {
  mps::Particles p;
  p.dimension = dimension;
  const int n = static_cast<int>(length / kL0 + 0.5);
  const int layers = static_cast<int>(depth / kL0 + 0.5);
  const int across = dimension == 3 ? n : 1;
  for (int j = 0; j < across; ++j) {
    for (int i = 0; i < n; ++i) {
      for (int k = -1; k < layers; ++k) {  // k = -1: the wall under the floor
        mps::Vec3 x = mps::Vec3::Zero();
        const int horizontal = vertical == 0 ? 1 : 0;
        x[horizontal] = (i + 0.5) * kL0;
        if (dimension == 3) x[vertical == 2 ? 1 : 2] = (j + 0.5) * kL0;
        x[vertical] = (k + 0.5) * kL0;
        p.add(x, mps::Vec3::Zero(), k < 0 ? mps::ParticleType::wall : mps::ParticleType::fluid);
      }
    }
  }
  return p;
}

mps::Vec3 axis(int a) { return mps::Vec3::Unit(a); }

class WaterHeight : public ::testing::TestWithParam<int> {};

// The top particle sits at depth - l0/2: the gauge reads the depth wherever it stands (on a lattice
// column, between two, at an odd place), exactly on the lattice (l0/2 is the most a surface of
// particles can be off, each particle standing for a cell: the bound of a moving surface).
TEST_P(WaterHeight, AStillTankReadsItsDepth) {
  const int d = GetParam();
  const int up = d == 3 ? 2 : 1;
  const double depth = 0.3;
  const mps::Particles p = still_tank(d, 0.4, depth, up);
  for (double x : {0.2, 0.21, 0.1337}) {
    mps::Vec3 foot = mps::Vec3::Zero();
    foot[0] = x;
    if (d == 3) foot[1] = 0.5 * (x + 0.1);
    const double h = mps::water_height(p, foot, axis(up), kL0);
    EXPECT_NEAR(h, depth, 1e-12) << "gauge at x = " << x;
  }
}

// Where no water is, the gauge reads 0 (water_height.hpp), not the floor's level or a neighbour's.
TEST_P(WaterHeight, ADryGaugeReadsZero) {
  const int d = GetParam();
  const int up = d == 3 ? 2 : 1;
  const mps::Particles p = still_tank(d, 0.4, 0.3, up);
  mps::Vec3 foot = mps::Vec3::Zero();
  foot[0] = 0.4 + 2.0 * kL0;  // beyond the water's edge by more than the gauge's radius
  if (d == 3) foot[1] = 0.2;
  EXPECT_EQ(mps::water_height(p, foot, axis(up), kL0), 0.0);
}

// A drop 5 l0 above the surface is not standing water: the reading stays the depth. A sheet
// passing over the gauge with no water under it reads 0.
TEST_P(WaterHeight, SprayAboveAnAirGapIsNotWater) {
  const int d = GetParam();
  const int up = d == 3 ? 2 : 1;
  const double depth = 0.1;
  mps::Particles p = still_tank(d, 0.4, depth, up);
  mps::Vec3 foot = mps::Vec3::Zero();
  foot[0] = 0.2;
  if (d == 3) foot[1] = 0.2;
  mps::Vec3 drop = foot;
  drop[up] = depth + 5.0 * kL0;
  p.add(drop, mps::Vec3::Zero(), mps::ParticleType::fluid);
  EXPECT_NEAR(mps::water_height(p, foot, axis(up), kL0), depth, 0.5 * kL0);
  mps::Vec3 raised = foot;
  raised[up] = -depth - 3.0 * kL0;  // the gauge's zero 3 l0 under the tank's floor: the water floats above it
  EXPECT_EQ(mps::water_height(p, raised, axis(up), kL0), 0.0);
}

// "Up" is the gauge's vector: a tank whose depth runs along x reads its depth along x.
TEST_P(WaterHeight, UpIsTheGaugesVertical) {
  const int d = GetParam();
  const double depth = 0.24;
  const mps::Particles p = still_tank(d, 0.4, depth, 0);
  mps::Vec3 foot(0.0, 0.2, d == 3 ? 0.2 : 0.0);
  EXPECT_NEAR(mps::water_height(p, foot, axis(0), kL0), depth, 0.5 * kL0);
}

// In a ProbeSet a water_height probe is one column (its name, metres) beside a wall_pressure
// probe's, and reads what water_height() reads; it needs no wall near it.
TEST_P(WaterHeight, AProbeSetGivesTheGaugeItsOwnColumn) {
  const int d = GetParam();
  const int up = d == 3 ? 2 : 1;
  const mps::Particles p = still_tank(d, 0.4, 0.3, up);
  std::vector<mps::ProbeSpec> specs(2);
  specs[0].name = "P";
  specs[0].position = p.position[0];  // a wall particle
  specs[1].name = "H";
  specs[1].kind = mps::ProbeKind::water_height;
  specs[1].position = mps::Vec3(0.2, 0.2, 0.0);
  specs[1].position[up] = 0.0;
  specs[1].up = axis(up);
  specs[1].spacing = kL0;
  const mps::ProbeSet probes(specs, p, kL0);
  EXPECT_EQ(probes.columns(), (std::vector<std::string>{"P", "H"}));
  const std::vector<double> values = probes.read(p);
  ASSERT_EQ(values.size(), 2u);
  EXPECT_EQ(values[1], mps::water_height(p, specs[1].position, axis(up), kL0));
  EXPECT_NEAR(values[1], 0.3, 0.5 * kL0);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, WaterHeight, ::testing::Values(2, 3));

}  // namespace
