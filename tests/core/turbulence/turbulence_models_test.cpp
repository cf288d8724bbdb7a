// The turbulence closures: the Smagorinsky eddy viscosity of a uniform shear (eq. 37), the
// homogeneous decay of k-epsilon (eqs. 38-40) against the closed-form solution of its ODEs, and the
// stress of a stream over a wall at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kernels/kernel_shakibaeinia.hpp"
#include "lattice_fixture.hpp"
#include "turbulence/turbulence_k_epsilon.hpp"
#include "turbulence/turbulence_sps_les.hpp"

namespace {

class TurbulenceModels : public ::testing::TestWithParam<int> {};

constexpr double kRe = 2.1;

TEST_P(TurbulenceModels, SpsEddyViscosityOfAUniformShearIsCsDeltaSquaredTimesTheShearRate) {
  // u = (s y, 0, 0): S_12 = S_21 = s/2, |S| = (2 S_ab S_ab)^(1/2) = s, nu_t = (Cs l0)^2 s.
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 10 : 16, kRe);
  const double shear = 3.0;  // 1/s
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    block.particles.velocity[i] = mps::Vec3(shear * block.particles.position[i].y(), 0.0, 0.0);
  }
  mps::TurbulenceSpsLes model(block.l0);
  model.compute_eddy_viscosity(block.particles, block.neighbours, block.kernel, block.scale(kRe));
  const double expected = std::pow(mps::TurbulenceSpsLes::kSmagorinsky * block.l0, 2) * shear;
  int checked = 0;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    if (!block.interior(i, kRe)) continue;
    EXPECT_NEAR(model.eddy_viscosity()[i], expected, 1e-9 * expected) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST_P(TurbulenceModels, SpsStressOfAUniformShearExertsNoForceInTheInterior) {
  // A uniform shear has a uniform stress: its divergence, eq. 34's (1/rho) div tau, is zero
  // where the neighbourhood (two radii: strain, then stress) is complete.
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 12 : 18, kRe);
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    block.particles.velocity[i] = mps::Vec3(2.0 * block.particles.position[i].y(), 0.0, 0.0);
  }
  mps::TurbulenceSpsLes model(block.l0);
  mps::ReferenceScales scales{block.scale(kRe), block.scale(kRe), block.scale(kRe)};
  std::vector<mps::Vec3> acceleration(block.particles.size(), mps::Vec3::Zero());
  model.add_acceleration(block.particles, block.neighbours, block.kernel, scales, 1e-3, acceleration);
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    if (block.interior(i, 2 * kRe + 1)) EXPECT_LT(acceleration[i].norm(), 1e-12) << "particle " << i;
  }
}

TEST_P(TurbulenceModels, KEpsilonHomogeneousDecayFollowsTheOdeSolution) {
  // Fluid at rest with uniform k, eps: no production, no diffusion, so dk/dt = -eps and
  // deps/dt = -C2 eps^2/k, whose solution is k = k0 (1 + (C2 - 1) eps0 t / k0)^(-1/(C2 - 1)),
  // eps = eps0 (1 + (C2 - 1) eps0 t / k0)^(-C2/(C2 - 1)). Explicit Euler with dt = T/2000.
  const int d = GetParam();
  LatticeBlock block(d, d == 3 ? 8 : 12, kRe);
  const double k0 = 0.01, eps0 = 0.02, c2 = mps::KEpsilonConstants{}.c2;
  mps::TurbulenceKEpsilon model(k0, eps0);
  mps::ReferenceScales scales{block.scale(kRe), block.scale(kRe), block.scale(kRe)};
  std::vector<mps::Vec3> acceleration(block.particles.size(), mps::Vec3::Zero());
  const double end = 1.0;  // k falls to about a third
  const int steps = 2000;
  for (int s = 0; s < steps; ++s) {
    model.add_acceleration(block.particles, block.neighbours, block.kernel, scales, end / steps, acceleration);
  }
  const double base = 1.0 + (c2 - 1.0) * eps0 * end / k0;
  const double k = k0 * std::pow(base, -1.0 / (c2 - 1.0));
  const double eps = eps0 * std::pow(base, -c2 / (c2 - 1.0));
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    EXPECT_NEAR(model.k()[i], k, 0.01 * k) << "particle " << i;
    EXPECT_NEAR(model.epsilon()[i], eps, 0.01 * eps) << "particle " << i;
  }
  EXPECT_LT(k, 0.5 * k0);  // the decay is substantial, not a trivially small change
}

// A stream at U over a floor at rest (two wall, two dummy layers; kernel 6 at 3.1 l0, as paper-wc), and a
// lone particle skimming the floor: the SPS stress of the shear next to the wall may slow the fluid,
// never speed it up. With a zero stress at the walls it did: -tau_i . sum_walls r_ij w/r^2 pushed every
// particle of the first row along U (issue 3: lone particles of the dam break ran up its right wall at up
// to 30 m/s).
TEST(TurbulenceAtWalls, SpsStressOfAStreamOverAWallNeverSpeedsItUp) {
  constexpr double l0 = 0.01, re = 3.1 * l0, speed = 2.0;
  mps::KernelShakibaeinia kernel;
  const auto sums = mps::lattice_sums(kernel, re, l0, 2);
  const mps::OperatorScale scale{re, sums.n0, sums.lambda};
  const mps::ReferenceScales scales{scale, scale, scale};
  for (int rows : {4, 0}) {  // a stream 4 l0 deep; a lone particle 0.6 l0 above the floor
    mps::Particles particles;
    for (int m = 0; m < 4; ++m) {
      for (int k = 0; k < 24; ++k) {
        particles.add(mps::Vec3((k + 0.5) * l0, -(m + 0.5) * l0, 0.0), mps::Vec3::Zero(),
                      m < 2 ? mps::ParticleType::wall : mps::ParticleType::dummy);
      }
    }
    for (int m = 0; m < rows; ++m) {
      for (int k = 0; k < 24; ++k) {
        particles.add(mps::Vec3((k + 0.5) * l0, (m + 0.5) * l0, 0.0), mps::Vec3(speed, 0.0, 0.0),
                      mps::ParticleType::fluid);
      }
    }
    if (rows == 0) particles.add(mps::Vec3(12 * l0, 0.6 * l0, 0.0), mps::Vec3(speed, 0.0, 0.0), mps::ParticleType::fluid);
    mps::NeighbourSearch neighbours;
    neighbours.configure(mps::Vec3(0.0, -5 * l0, 0.0), mps::Vec3(24 * l0, 6 * l0, 0.0), re, 2);
    neighbours.build(particles.position, particles.type);
    mps::TurbulenceSpsLes model(l0);
    std::vector<mps::Vec3> acceleration(particles.size(), mps::Vec3::Zero());
    model.add_acceleration(particles, neighbours, kernel, scales, 1e-3, acceleration);
    int checked = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double x = particles.position[i].x();
      if (!particles.is_fluid(i) || x < 2 * re || x > 24 * l0 - 2 * re) continue;  // whole columns on both sides
      EXPECT_LE(acceleration[i].x(), 0.0) << "rows " << rows << ", particle at y = " << particles.position[i].y();
      ++checked;
    }
    EXPECT_GT(checked, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, TurbulenceModels, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

}  // namespace
