// The MPS operators on a perfect lattice: the gradient exact for linear fields
// (eqs. 12, 16), the Laplacian of eq. 14 within 2% for quadratic fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "lattice_fixture.hpp"
#include "operators/pressure_gradient.hpp"
#include "operators/viscous_laplacian.hpp"

namespace {

class Operators : public ::testing::TestWithParam<int> {};

template <typename Gradient>
void expect_exact_on_linear_pressure(int dimension) {
  const double re = 2.1;
  LatticeBlock block(dimension, dimension == 3 ? 10 : 16, re);
  const mps::Vec3 slope(1200.0, -9810.0, dimension == 3 ? 350.0 : 0.0);  // Pa/m
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    block.particles.pressure[i] = 5000.0 + slope.dot(block.particles.position[i]);
  }
  std::vector<mps::Vec3> acceleration;
  const double rho = 1000.0;
  Gradient().accelerate(block.particles, block.neighbours, block.kernel, block.scale(re), rho, acceleration);
  int checked = 0;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    if (!block.interior(i, re)) continue;
    const mps::Vec3 expected = -slope / rho;
    EXPECT_LT((acceleration[i] - expected).norm(), 1e-9 * expected.norm()) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST_P(Operators, StandardGradientIsExactOnLinearFields) { expect_exact_on_linear_pressure<mps::GradientStandard>(GetParam()); }

TEST_P(Operators, PminGradientIsExactOnLinearFieldsOfAFullLattice) {
  // Eq. 16 adds (p_i - pmin) sum_j r_ij w/r^2, which a symmetric neighbourhood cancels.
  expect_exact_on_linear_pressure<mps::GradientPmin>(GetParam());
}

TEST_P(Operators, PminGradientIsRepulsive) {
  // Eq. 16 uses p_j - pmin_i >= 0: no particle is ever pulled towards another. Of a pair,
  // the low-pressure one is pushed away and the high one feels nothing (p_j = pmin_i);
  // eq. 12 would pull the high one towards the low one.
  const int dimension = GetParam();
  const double re = 2.1;
  const double l0 = 0.01;
  mps::Particles pair;
  pair.dimension = dimension;
  pair.add(mps::Vec3(0.05, 0.05, 0.0), mps::Vec3::Zero(), mps::ParticleType::fluid);
  pair.add(mps::Vec3(0.06, 0.05, 0.0), mps::Vec3::Zero(), mps::ParticleType::fluid);
  pair.pressure = {100.0, 300.0};
  mps::NeighbourSearch search;
  search.configure(mps::Vec3::Zero(), mps::Vec3::Constant(0.1), re * l0, dimension);
  search.build(pair.position, pair.type);
  const mps::KernelKoshizuka kernel;
  const auto sums = mps::lattice_sums(kernel, re * l0, l0, dimension);
  std::vector<mps::Vec3> acceleration;
  mps::GradientPmin().accelerate(pair, search, kernel, {re * l0, sums.n0, sums.lambda}, 1000.0, acceleration);
  EXPECT_LT(acceleration[0].x(), 0.0);
  EXPECT_EQ(acceleration[1].x(), 0.0);
  mps::GradientStandard().accelerate(pair, search, kernel, {re * l0, sums.n0, sums.lambda}, 1000.0, acceleration);
  EXPECT_LT(acceleration[0].x(), 0.0);
  EXPECT_LT(acceleration[1].x(), 0.0);  // the attraction that eq. 16 removes
}

TEST_P(Operators, LaplacianIsWithinTwoPercentOnQuadraticFields) {
  const int dimension = GetParam();
  for (double re : {2.1, 3.1, 4.0}) {
    LatticeBlock block(dimension, dimension == 3 ? 12 : 20, re);
    for (std::size_t i = 0; i < block.particles.size(); ++i) {
      const mps::Vec3& x = block.particles.position[i];
      // u = (x^2, x y + y^2, 0): lap u = (2, 2, 0).
      block.particles.velocity[i] = mps::Vec3(x.x() * x.x(), x.x() * x.y() + x.y() * x.y(), 0.0);
    }
    std::vector<mps::Vec3> laplacian;
    mps::LaplacianStandard standard;
    standard.calibrate(block.kernel, re * block.l0, block.l0, dimension);
    standard.apply(block.particles, block.neighbours, block.kernel, block.scale(re), mps::PairSource::rows, laplacian);
    int checked = 0;
    for (std::size_t i = 0; i < block.particles.size(); ++i) {
      if (!block.interior(i, re)) continue;
      EXPECT_NEAR(laplacian[i].x(), 2.0, 0.02 * 2.0) << "re = " << re << " l0, particle " << i;
      EXPECT_NEAR(laplacian[i].y(), 2.0, 0.02 * 2.0) << "re = " << re << " l0, particle " << i;
      ++checked;
    }
    EXPECT_GT(checked, 0) << "re = " << re;
  }
}

TEST_P(Operators, NeighbourSearchFindsExactlyThePairsWithinTheRadius) {
  const int dimension = GetParam();
  const double re = 2.1;
  LatticeBlock block(dimension, dimension == 3 ? 8 : 14, re);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.3 * block.l0, 0.3 * block.l0);
  for (auto& x : block.particles.position) {
    for (int a = 0; a < dimension; ++a) x[a] = std::clamp(x[a] + jitter(random), 0.0, block.cells * block.l0 - 1e-9);
  }
  block.neighbours.build(block.particles.position, block.particles.type);
  const double radius = re * block.l0;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    std::vector<int> brute;
    for (std::size_t j = 0; j < block.particles.size(); ++j) {
      if (j != i && (block.particles.position[j] - block.particles.position[i]).norm() < radius) brute.push_back(j);
    }
    std::vector<int> found;
    for (std::size_t k = block.neighbours.begin(i); k < block.neighbours.end(i); ++k) {
      found.push_back(block.neighbours.neighbour(k));
    }
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, brute) << "particle " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, Operators, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

}  // namespace
