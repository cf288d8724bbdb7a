// The repulsive pressure gradients (eqs. 17, 19) and the divergence (eq. 13) on a perfect
// lattice: what each provably does on linear fields, and their sign on a pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "lattice_fixture.hpp"
#include "operators/pressure_gradient.hpp"
#include "operators/velocity_operators.hpp"

namespace {

class GradientForms : public ::testing::TestWithParam<int> {};

constexpr double kRe = 2.1;
constexpr double kRho = 1000.0;

// p = 5000 + slope . x on a lattice block; returns the block with its accelerations.
std::vector<mps::Vec3> accelerate_linear(const mps::PressureGradient& gradient, LatticeBlock& block,
                                         const mps::Vec3& slope) {
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    block.particles.pressure[i] = 5000.0 + slope.dot(block.particles.position[i]);
  }
  std::vector<mps::Vec3> acceleration;
  gradient.accelerate(block.particles, block.neighbours, block.kernel, block.scale(kRe), kRho, acceleration);
  return acceleration;
}

mps::Vec3 slope_for(int d) { return mps::Vec3(1200.0, -9810.0, d == 3 ? 350.0 : 0.0); }

TEST_P(GradientForms, RepulsiveSumIsExactOnLinearFieldsOfAFullLattice) {
  // Eq. 17: sum (p_i + p_j) r w/r^2 = sum (p_j - p_i) r w/r^2 + 2 p_i sum r w/r^2, and the last
  // sum vanishes on a symmetric neighbourhood.
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 10 : 16, kRe);
  const auto a = accelerate_linear(mps::GradientRepulsiveSum(), block, slope_for(d));
  int checked = 0;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    if (!block.interior(i, kRe)) continue;
    EXPECT_LT((a[i] + slope_for(d) / kRho).norm(), 1e-9 * slope_for(d).norm() / kRho) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST_P(GradientForms, KhayyerGotohVanishesOnLinearFieldsOfAFullLattice) {
  // Eq. 19: p_i - pmin_i is the same constant c for every interior particle of a linear field,
  // so f = 2c for every pair and sum 2c r w/r^2 = 0. The CMPS form is not a consistent gradient;
  // its force comes from the disorder of the arrangement (that is its design: momentum first).
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 12 : 18, kRe);
  const auto a = accelerate_linear(mps::GradientKhayyerGotoh(), block, slope_for(d));
  const double margin = kRe + 1.0;  // neighbours' own minima must see full neighbourhoods too
  int checked = 0;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    if (!block.interior(i, margin)) continue;
    EXPECT_LT(a[i].norm(), 1e-9 * slope_for(d).norm() / kRho) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST_P(GradientForms, KhayyerGotohConservesMomentumForAnyPressure) {
  // Eq. 19 is antisymmetric in (i, j): the pair forces cancel, sum_i a_i = 0.
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 8 : 14, kRe);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> pressure(0.0, 1e4);
  for (auto& p : block.particles.pressure) p = pressure(random);
  std::vector<mps::Vec3> a;
  mps::GradientKhayyerGotoh().accelerate(block.particles, block.neighbours, block.kernel, block.scale(kRe), kRho, a);
  mps::Vec3 total = mps::Vec3::Zero();
  double scale = 0.0;
  for (const auto& ai : a) {
    total += ai;
    scale += ai.norm();
  }
  EXPECT_LT(total.norm(), 1e-12 * scale);
}

TEST_P(GradientForms, StandardCorrectedIsExactOnLinearFieldsWhereTheNeighbourhoodIsCut) {
  // Eq. 12 times M_i^-1: at the block's faces and corners (a free surface, a corner) eq. 12 alone
  // gives M_i grad p, which is not grad p; with the moment matrix every particle gets grad p.
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 8 : 12, kRe);
  const mps::Vec3 expected = -slope_for(d) / kRho;
  const auto corrected = accelerate_linear(mps::GradientStandardCorrected(), block, slope_for(d));
  const auto plain = accelerate_linear(mps::GradientStandard(), block, slope_for(d));
  double worst_plain = 0.0;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    EXPECT_LT((corrected[i] - expected).norm(), 1e-9 * expected.norm()) << "particle " << i;
    worst_plain = std::max(worst_plain, (plain[i] - expected).norm() / expected.norm());
  }
  EXPECT_GT(worst_plain, 0.2);  // eq. 12 alone is a third or more off at the corners
}

// Two particles l0 apart with pressures 100 and 300 Pa.
std::vector<mps::Vec3> pair_acceleration(const mps::PressureGradient& gradient, int d) {
  const double l0 = 0.01;
  mps::Particles pair;
  pair.dimension = d;
  pair.add(mps::Vec3(0.05, 0.05, 0.0), mps::Vec3::Zero(), mps::ParticleType::fluid);
  pair.add(mps::Vec3(0.06, 0.05, 0.0), mps::Vec3::Zero(), mps::ParticleType::fluid);
  pair.pressure = {100.0, 300.0};
  mps::NeighbourSearch search;
  search.configure(mps::Vec3::Zero(), mps::Vec3::Constant(0.1), kRe * l0, d);
  search.build(pair.position, pair.type);
  const mps::KernelKoshizuka kernel;
  const auto sums = mps::lattice_sums(kernel, kRe * l0, l0, d);
  std::vector<mps::Vec3> a;
  gradient.accelerate(pair, search, kernel, {kRe * l0, sums.n0, sums.lambda}, kRho, a);
  return a;
}

TEST_P(GradientForms, RepulsiveSumAndKhayyerGotohPushEveryPairApart) {
  for (const auto* gradient : std::initializer_list<const mps::PressureGradient*>{
           new mps::GradientRepulsiveSum(), new mps::GradientKhayyerGotoh()}) {
    const auto a = pair_acceleration(*gradient, GetParam());
    EXPECT_LT(a[0].x(), 0.0);  // the left one moves left
    EXPECT_GT(a[1].x(), 0.0);  // the right one moves right
    EXPECT_NEAR(a[0].x(), -a[1].x(), 1e-12 * std::abs(a[0].x()));  // equal and opposite
    delete gradient;
  }
}

TEST_P(GradientForms, DivergenceAndVelocityGradientAreExactOnLinearFields) {
  // Eqs. 13 and 36 on u = A x: grad u = A, div u = trace A, on a full lattice.
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 10 : 16, kRe);
  mps::Mat3 A;
  A << 0.3, -1.2, 0.5, 2.0, -0.7, 0.1, -0.4, 0.9, 0.25;
  if (d == 2) A.row(2).setZero(), A.col(2).setZero();
  for (std::size_t i = 0; i < block.particles.size(); ++i) block.particles.velocity[i] = A * block.particles.position[i];
  std::vector<double> div;
  std::vector<mps::Mat3> grad;
  mps::ParticleShares shares;
  mps::velocity_divergence(block.particles, block.neighbours, block.kernel, block.scale(kRe),
                           block.particles.velocity, div, shares);
  mps::velocity_gradient(block.particles, block.neighbours, block.kernel, block.scale(kRe),
                         block.particles.velocity, grad, shares);
  int checked = 0;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    if (!block.interior(i, kRe)) continue;
    EXPECT_NEAR(div[i], A.trace(), 1e-9) << "particle " << i;
    EXPECT_LT((grad[i] - A).norm(), 1e-9) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, GradientForms, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

}  // namespace
