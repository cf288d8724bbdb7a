// Dynamic stabilisation (Tsuruta, Khayyer & Gotoh 2013): a fluid pair closer than the reference
// distance ends the step at it, conserving momentum; against a wall, which stays at rest, the fluid
// particle takes its share 1/2; pairs at or beyond the distance (the still lattice) are untouched.
#include <gtest/gtest.h>

#include "collision/dynamic_stabilisation.hpp"

namespace {

constexpr double kL0 = 0.01;
constexpr double kDt = 1e-3;
constexpr double kDistance = 0.9 * kL0;

// Particle 0 (fluid) at the origin moving at (1, 0.3); particle 1 of `other` type at `gap` l0 along
// (3, 4)/5, moving at `other_velocity`; the search reaches 2.1 l0. The positions are r^{n+1}.
struct Pair {
  mps::Particles particles;
  mps::NeighbourSearch neighbours;
  mps::DynamicStabilisation ds{kDistance};

  Pair(mps::ParticleType other, double gap, const mps::Vec3& other_velocity) {
    particles.add(mps::Vec3::Zero(), mps::Vec3(1.0, 0.3, 0.0), mps::ParticleType::fluid);
    particles.add(gap * kL0 * direction(), other_velocity, other);
    neighbours.configure(mps::Vec3::Constant(-5 * kL0), mps::Vec3::Constant(5 * kL0), 2.1 * kL0, 2);
    neighbours.build(particles.position, particles.type);
  }
  static mps::Vec3 direction() { return mps::Vec3(0.6, 0.8, 0.0); }
  double distance() const { return (particles.position[1] - particles.position[0]).norm(); }
  mps::Vec3 momentum() const { return particles.velocity[0] + particles.velocity[1]; }
};

TEST(DynamicStabilisation, FluidPairCloserThanTheDistanceEndsTheStepAtItConservingMomentum) {
  Pair pair(mps::ParticleType::fluid, 0.6, mps::Vec3(-0.5, 0.2, 0.0));
  const mps::Vec3 before = pair.momentum();
  const mps::Vec3 centre = 0.5 * (pair.particles.position[0] + pair.particles.position[1]);
  pair.ds.after_correction(pair.particles, pair.neighbours, kDt);
  EXPECT_NEAR(pair.distance(), kDistance, 1e-15);
  EXPECT_NEAR((pair.momentum() - before).norm(), 0.0, 1e-12);
  EXPECT_NEAR((0.5 * (pair.particles.position[0] + pair.particles.position[1]) - centre).norm(), 0.0, 1e-15);
  // The change is along the pair's line: the tangential relative velocity is kept.
  const mps::Vec3 tangent(-0.8, 0.6, 0.0);
  EXPECT_NEAR((pair.particles.velocity[1] - pair.particles.velocity[0]).dot(tangent),
              (mps::Vec3(-0.5, 0.2, 0.0) - mps::Vec3(1.0, 0.3, 0.0)).dot(tangent), 1e-12);
}

TEST(DynamicStabilisation, FixedWallPartnerStaysAndTheFluidParticleClosesHalfTheGap) {
  // The DS paper's share rho_j/(rho_i + rho_j) = 1/2: from 0.6 l0 to 0.75 l0 against a wall at rest.
  for (auto other : {mps::ParticleType::wall, mps::ParticleType::dummy}) {
    Pair pair(other, 0.6, mps::Vec3::Zero());
    const mps::Vec3 wall = pair.particles.position[1];
    const mps::Vec3 velocity = pair.particles.velocity[0];
    pair.ds.after_correction(pair.particles, pair.neighbours, kDt);
    EXPECT_NEAR(pair.distance(), 0.75 * kL0, 1e-15);
    EXPECT_NEAR((pair.particles.velocity[0] - velocity + 0.15 * kL0 / kDt * Pair::direction()).norm(), 0.0, 1e-12);
    EXPECT_EQ(pair.particles.position[1], wall);
    EXPECT_EQ(pair.particles.velocity[1], mps::Vec3::Zero());
  }
}

TEST(DynamicStabilisation, PairsAtOrBeyondTheDistanceAreUntouched) {
  for (double gap : {1.0, 1.5}) {
    for (auto other : {mps::ParticleType::fluid, mps::ParticleType::wall}) {
      Pair pair(other, gap, mps::Vec3(-3.0, 0.0, 0.0));  // closing in fast, but not yet too close
      const mps::Particles before = pair.particles;
      pair.ds.after_correction(pair.particles, pair.neighbours, kDt);
      for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(pair.particles.velocity[i], before.velocity[i]);
        EXPECT_EQ(pair.particles.position[i], before.position[i]);
      }
    }
  }
}

TEST(DynamicStabilisation, BeforeThePressureNothingChanges) {
  Pair pair(mps::ParticleType::fluid, 0.5, mps::Vec3(-1.0, 0.0, 0.0));
  const mps::Particles before = pair.particles;
  pair.ds.apply(pair.particles, pair.neighbours, kDt, true);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(pair.particles.position[i], before.position[i]);
}

}  // namespace
