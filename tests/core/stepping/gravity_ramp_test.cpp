// physics.gravity_ramp_time: gravity rises smoothly from 0 to its full value (core/stepping/gravity_ramp.hpp).
#include <gtest/gtest.h>

#include "stepping/gravity_ramp.hpp"

namespace {

TEST(GravityRamp, ZeroRampTimeIsFullGravityFromTheStart) {
  EXPECT_DOUBLE_EQ(mps::gravity_ramp_factor(0.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(mps::gravity_ramp_factor(0.3, 0.0), 1.0);
}

TEST(GravityRamp, RisesMonotonicallyFromZeroToOneWithHalfAtMidRamp) {
  const double ramp = 0.5;
  EXPECT_DOUBLE_EQ(mps::gravity_ramp_factor(0.0, ramp), 0.0);
  EXPECT_NEAR(mps::gravity_ramp_factor(0.25, ramp), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(mps::gravity_ramp_factor(0.5, ramp), 1.0);
  EXPECT_DOUBLE_EQ(mps::gravity_ramp_factor(2.0, ramp), 1.0);
  double last = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double f = mps::gravity_ramp_factor(k * ramp / 100.0, ramp);
    EXPECT_GT(f, last);
    last = f;
  }
}

TEST(GravityRamp, StartsAndEndsWithZeroSlope) {
  // Smooth at both ends: the rate of loading is 0 when the ramp starts and when it stops, so
  // neither end is a step in dg/dt (f ~ (pi t / 2 T)^2 near 0).
  const double ramp = 1.0, h = 1e-4;
  EXPECT_LT(mps::gravity_ramp_factor(h, ramp) / h, 1e-3);
  EXPECT_LT((1.0 - mps::gravity_ramp_factor(ramp - h, ramp)) / h, 1e-3);
}

}  // namespace
