// The collision step (Koshizuka et al. 1998): momentum exchange of equal masses, fixed walls
// at rest, and pairs tested where the step takes them; the wall_surface model's wall, which no
// particle crosses (issue 3).
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "collision/collision_model.hpp"

namespace {

constexpr double kL0 = 0.01;
constexpr double kDt = 1e-3;
constexpr double kRestitution = 0.2;

// Particle 0 (fluid) at the origin moving along +x at `speed`; particle 1 of `other` type at
// `gap` l0 along x with velocity `other_speed`; the search reaches 2.1 l0.
struct Pair {
  mps::Particles particles;
  mps::NeighbourSearch neighbours;
  mps::CollisionKoshizuka collision{0.5 * kL0, kRestitution};

  Pair(mps::ParticleType other, double gap, double speed, double other_speed) {
    particles.add(mps::Vec3::Zero(), mps::Vec3(speed, 0.0, 0.0), mps::ParticleType::fluid);
    particles.add(mps::Vec3(gap * kL0, 0.0, 0.0), mps::Vec3(other_speed, 0.0, 0.0), other);
    neighbours.configure(mps::Vec3::Constant(-5 * kL0), mps::Vec3::Constant(5 * kL0), 2.1 * kL0, 2);
    neighbours.build(particles.position, particles.type);
  }
  double u(int i) const { return particles.velocity[i].x(); }
};

TEST(CollisionModel, FluidPairExchangesMomentumAndSeparatesAtRestitutionTimesApproach) {
  Pair pair(mps::ParticleType::fluid, 0.4, 1.0, -1.0);
  pair.collision.apply(pair.particles, pair.neighbours, kDt, true);
  EXPECT_NEAR(pair.u(0) + pair.u(1), 0.0, 1e-12);                   // momentum of equal masses
  EXPECT_NEAR(pair.u(1) - pair.u(0), kRestitution * 2.0, 1e-12);     // separating at e |v|
}

TEST(CollisionModel, FixedWallTakesHalfTheImpulseOfEqualMassesAndStaysAtRest) {
  for (auto other : {mps::ParticleType::wall, mps::ParticleType::dummy}) {
    Pair pair(other, 0.4, 1.0, 0.0);
    pair.collision.apply(pair.particles, pair.neighbours, kDt, true);
    EXPECT_NEAR(pair.u(0), 1.0 - 0.5 * (1.0 + kRestitution), 1e-12);
    EXPECT_EQ(pair.u(1), 0.0);
  }
}

TEST(CollisionModel, AtPredictedPositionsTheParticleMovesWithItsVelocityChange) {
  Pair pair(mps::ParticleType::wall, 0.4, 1.0, 0.0);
  pair.collision.apply(pair.particles, pair.neighbours, kDt, true);
  EXPECT_NEAR(pair.particles.position[0].x(), -kDt * 0.5 * (1.0 + kRestitution), 1e-15);
}

TEST(CollisionModel, AtStartPositionsPairsAreTestedWhereTheStepTakesThemAndNothingMoves) {
  // 0.6 l0 apart now, 0.4 l0 at the end of the step (0.2 l0 per step): a collision.
  const double speed = 0.2 * kL0 / kDt;
  Pair closing(mps::ParticleType::wall, 0.6, speed, 0.0);
  closing.collision.apply(closing.particles, closing.neighbours, kDt, false);
  EXPECT_NEAR(closing.u(0), speed * (1.0 - 0.5 * (1.0 + kRestitution)), 1e-12);
  EXPECT_EQ(closing.particles.position[0].x(), 0.0);
  // 0.4 l0 apart now but separating: no collision.
  Pair opening(mps::ParticleType::wall, 0.4, -1.0, 0.0);
  opening.collision.apply(opening.particles, opening.neighbours, kDt, false);
  EXPECT_EQ(opening.u(0), -1.0);
}

// Fluid particles at r^n with their velocities; the search reaches 2.1 l0.
struct Cloud {
  mps::Particles particles;
  mps::NeighbourSearch neighbours;
  mps::CollisionKoshizuka collision{0.5 * kL0, kRestitution};

  explicit Cloud(const std::vector<std::pair<mps::Vec3, mps::Vec3>>& positions_and_velocities) {
    for (const auto& [x, u] : positions_and_velocities) particles.add(x, u, mps::ParticleType::fluid);
    neighbours.configure(mps::Vec3::Constant(-5 * kL0), mps::Vec3::Constant(5 * kL0), 2.1 * kL0, 2);
    neighbours.build(particles.position, particles.type);
  }
};

// A pair that passes through the collision distance within the step: 0.8 l0 apart along x and 0.3 l0
// along y at r^n, closing along x by 1.6 l0 in the step, so that where the step ends they are 0.85 l0
// apart (the test there, [mps.c]'s, sees nothing). They first touch at a quarter of the step, where
// r_ij = (0.4, 0.3) l0: the normal (0.8, 0.6) takes (1 + e)/2 of the approach 1.28 l0/dt along it.
TEST(CollisionModel, APairThatPassesThroughTheDistanceWithinTheStepCollidesWhereItFirstTouches) {
  const double speed = 0.8 * kL0 / kDt;
  Cloud pair({{mps::Vec3::Zero(), mps::Vec3(speed, 0.0, 0.0)},
              {mps::Vec3(0.8 * kL0, 0.3 * kL0, 0.0), mps::Vec3(-speed, 0.0, 0.0)}});
  pair.collision.apply(pair.particles, pair.neighbours, kDt, false);
  const mps::Vec3 normal(0.8, 0.6, 0.0);
  const mps::Vec3 change = -0.5 * (1.0 + kRestitution) * (2.0 * speed * normal.x()) * normal;
  EXPECT_NEAR((pair.particles.velocity[0] - mps::Vec3(speed, 0.0, 0.0) - change).norm(), 0.0, 1e-12 * speed);
  EXPECT_NEAR((pair.particles.velocity[0] + pair.particles.velocity[1]).norm(), 0.0, 1e-12 * speed);
}

// B runs into A, which C rests 0.55 l0 behind (at r*, the PND step): the collision moves A by dt times
// its change, 0.3 l0 toward C, and A would end the step 0.25 l0 from C and closing. The passes go on
// until no pair within the distance closes in; momentum is kept.
TEST(CollisionModel, APushOntoAThirdParticleIsResolvedByTheNextPass) {
  const double speed = 0.5 * kL0 / kDt;
  Cloud line({{mps::Vec3(-0.55 * kL0, 0.0, 0.0), mps::Vec3::Zero()},            // C
              {mps::Vec3::Zero(), mps::Vec3::Zero()},                            // A
              {mps::Vec3(0.4 * kL0, 0.0, 0.0), mps::Vec3(-speed, 0.0, 0.0)}});  // B
  line.collision.apply(line.particles, line.neighbours, kDt, true);
  const auto& x = line.particles.position;
  const auto& u = line.particles.velocity;
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const mps::Vec3 rij = x[j] - x[i];
      if (rij.norm() < 0.5 * kL0) EXPECT_GE((u[j] - u[i]).dot(rij), 0.0) << "pair " << i << ", " << j;
    }
  }
  EXPECT_LT(u[0].x(), 0.0);  // C was hit
  EXPECT_NEAR(u[0].x() + u[1].x() + u[2].x(), -speed, 1e-12 * speed);
}

// A floor of two wall and two dummy layers under y = 0 (particles at x = (k + 1/2) l0, y = -(m + 1/2) l0,
// as the lattice scene puts them) and one fluid particle at `start` moving at `velocity`.
struct Floor {
  mps::Particles particles;
  mps::NeighbourSearch neighbours;
  mps::CollisionWallSurface collision{0.5 * kL0, kRestitution, 0.5 * kL0, 3.1 * kL0};

  Floor(const mps::Vec3& start, const mps::Vec3& velocity) {
    particles.add(start, velocity, mps::ParticleType::fluid);
    for (int m = 0; m < 4; ++m) {
      for (int k = -8; k < 8; ++k) {
        particles.add(mps::Vec3((k + 0.5) * kL0, -(m + 0.5) * kL0, 0.0), mps::Vec3::Zero(),
                      m < 2 ? mps::ParticleType::wall : mps::ParticleType::dummy);
      }
    }
    neighbours.configure(mps::Vec3(-10 * kL0, -6 * kL0, 0.0), mps::Vec3(10 * kL0, 6 * kL0, 0.0), 3.1 * kL0, 2);
    neighbours.build(particles.position, particles.type);
  }
  // A whole step of the divergence form without pressure: collision at r^n, r^{n+1} = r^n + dt u,
  // then the end-of-step test.
  void step() {
    collision.apply(particles, neighbours, kDt, false);
    particles.position[0] += kDt * particles.velocity[0];
    collision.after_correction(particles, neighbours, kDt);
  }
  const mps::Vec3& x() const { return particles.position[0]; }
  const mps::Vec3& u() const { return particles.velocity[0]; }
};

// Midway between two wall particles (x = 0), where the pair collision of [mps.c] never acts (the
// particle is l0/2 from both as it passes between them): shot at the floor fast enough to cross
// both wall layers in one step, it ends the step above the wall surface y = 0, bouncing at e v.
// Midway and above a wall particle the normal is exact by symmetry; in between, the normal of the
// discrete wall leans a little (3.4e-3 rad at 0.2 l0 from a column): 1 % of the speed allowed.
TEST(CollisionWallSurface, AParticleShotAtTheWallBetweenTwoWallParticlesDoesNotCross) {
  const double speed = 2.5 * kL0 / kDt;
  for (double x : {0.0, 0.5 * kL0, 0.2 * kL0}) {  // midway, above a wall particle, in between
    Floor floor(mps::Vec3(x, 0.6 * kL0, 0.0), mps::Vec3(0.0, -speed, 0.0));
    floor.step();
    EXPECT_GE(floor.x().y(), 0.0) << "x = " << x;
    EXPECT_NEAR(floor.u().y(), kRestitution * speed, 1e-2 * speed) << "x = " << x;
    EXPECT_NEAR(floor.u().x(), 0.0, 1e-2 * speed) << "x = " << x;
  }
}

// The pair model lets the same particle through midway: the gap the wall_surface model closes.
TEST(CollisionWallSurface, ThePairModelOfMpsCLetsTheMidwayParticleThrough) {
  Floor floor(mps::Vec3(0.0, 0.6 * kL0, 0.0), mps::Vec3(0.0, -2.5 * kL0 / kDt, 0.0));
  mps::CollisionKoshizuka pairs{0.5 * kL0, kRestitution};
  pairs.apply(floor.particles, floor.neighbours, kDt, false);
  EXPECT_EQ(floor.u().y(), -2.5 * kL0 / kDt);
}

// Skimming along the floor and sinking into it, the particle keeps its velocity along the wall and
// only its normal velocity is reversed (and scaled by e).
TEST(CollisionWallSurface, OnlyTheNormalVelocityIsReversed) {
  const mps::Vec3 velocity(3.0, -0.8 * kL0 / kDt, 0.0);
  Floor floor(mps::Vec3(0.0, 0.55 * kL0, 0.0), velocity);
  floor.step();
  EXPECT_NEAR(floor.u().x(), velocity.x(), 1e-9 * velocity.norm());
  EXPECT_NEAR(floor.u().y(), -kRestitution * velocity.y(), 1e-9 * velocity.norm());
  EXPECT_GE(floor.x().y(), 0.0);
}

// In front of the surface, or leaving it, nothing changes: a particle one l0 above the floor (where
// the fluid rests) moving down by a quarter l0 per step, and one beyond the surface moving away.
TEST(CollisionWallSurface, NothingChangesInFrontOfTheSurfaceOrWhenLeavingIt) {
  const mps::Vec3 down(0.0, -0.25 * kL0 / kDt, 0.0);
  Floor resting(mps::Vec3(0.0, 1.0 * kL0, 0.0), down);
  resting.step();
  EXPECT_EQ(resting.u(), down);
  Floor leaving(mps::Vec3(0.0, -0.1 * kL0, 0.0), -down);
  leaving.step();
  EXPECT_EQ(leaving.u(), -down);
}

// The end-of-step test alone: a particle that the pressure gradient put beyond the surface (the
// collision before the pressure saw it in front) is turned back and moved by dt times its change.
TEST(CollisionWallSurface, TheEndOfTheStepCatchesWhatThePressureGradientPushedThrough) {
  const double speed = 0.3 * kL0 / kDt;
  Floor floor(mps::Vec3(0.0, -0.1 * kL0, 0.0), mps::Vec3(0.0, -speed, 0.0));
  floor.collision.after_correction(floor.particles, floor.neighbours, kDt);
  EXPECT_NEAR(floor.u().y(), kRestitution * speed, 1e-9 * speed);
  EXPECT_NEAR(floor.x().y(), -0.1 * kL0 + kDt * (1.0 + kRestitution) * speed, 1e-12);
}

// Fluid pairs collide as in Koshizuka et al. (1998).
TEST(CollisionWallSurface, FluidPairsExchangeMomentumAsInThePairModel) {
  mps::Particles particles;
  particles.add(mps::Vec3::Zero(), mps::Vec3(1.0, 0.0, 0.0), mps::ParticleType::fluid);
  particles.add(mps::Vec3(0.4 * kL0, 0.0, 0.0), mps::Vec3(-1.0, 0.0, 0.0), mps::ParticleType::fluid);
  mps::NeighbourSearch neighbours;
  neighbours.configure(mps::Vec3::Constant(-5 * kL0), mps::Vec3::Constant(5 * kL0), 2.1 * kL0, 2);
  neighbours.build(particles.position, particles.type);
  mps::CollisionWallSurface collision{0.5 * kL0, kRestitution, 0.5 * kL0, 3.1 * kL0};
  collision.apply(particles, neighbours, kDt, true);
  EXPECT_NEAR(particles.velocity[0].x() + particles.velocity[1].x(), 0.0, 1e-12);
  EXPECT_NEAR(particles.velocity[1].x() - particles.velocity[0].x(), kRestitution * 2.0, 1e-12);
}

}  // namespace

// A row of 20 particles 0.45 l0 apart, the first running into the others at rest: each pass hands
// the impulse on to the next pair only, so the 16 passes end with pairs still closing in, and the
// step says so (the run counts it, summary.json); a lone pair settles within the passes.
TEST(CollisionModel, PassesThatRunOutWithPairsStillClosingInAreReported) {
  const double speed = 0.2 * kL0 / kDt;
  std::vector<std::pair<mps::Vec3, mps::Vec3>> row;
  for (int k = 0; k < 20; ++k) {
    row.emplace_back(mps::Vec3((-4.4 + 0.45 * k) * kL0, 0.0, 0.0), mps::Vec3(k == 0 ? speed : 0.0, 0.0, 0.0));
  }
  Cloud chain(row);
  EXPECT_FALSE(chain.collision.apply(chain.particles, chain.neighbours, kDt, false));
  Cloud pair({row[0], row[1]});
  EXPECT_TRUE(pair.collision.apply(pair.particles, pair.neighbours, kDt, false));
}
