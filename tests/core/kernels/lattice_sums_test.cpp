// n0 and lambda of kernel 3 as lattice sums (EQUATIONS.md section A table).
#include <gtest/gtest.h>

#include "kernels/kernel_koshizuka.hpp"
#include "kernels/reference_values.hpp"

namespace {

struct Tabulated {
  double re;
  int dimension;
  double n0;
  double lambda;  // in l0^2
};

class LatticeSumsOfKernel3 : public ::testing::TestWithParam<Tabulated> {};

TEST_P(LatticeSumsOfKernel3, MatchTheTabulatedValues) {
  const Tabulated t = GetParam();
  const double l0 = 0.012;  // any spacing: n0 is dimensionless and lambda scales with l0^2
  const mps::LatticeSums s = mps::lattice_sums(mps::KernelKoshizuka(), t.re * l0, l0, t.dimension);
  // The table gives four decimals.
  EXPECT_NEAR(s.n0, t.n0, 1e-4);
  EXPECT_NEAR(s.lambda / (l0 * l0), t.lambda, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(EquationsSheet, LatticeSumsOfKernel3,
                         ::testing::Values(Tabulated{2.1, 2, 6.5397, 1.3884}, Tabulated{3.1, 2, 18.9764, 2.4485},
                                           Tabulated{4.0, 2, 35.6092, 3.7071}, Tabulated{2.1, 3, 14.4186, 1.7017},
                                           Tabulated{3.1, 3, 54.3212, 3.2434},
                                           Tabulated{4.0, 3, 123.9916, 5.2120}));

TEST(LatticeSums, DifferFromTheContinuumLambdaAtSmallRadius) {
  // Integral lambda of kernel 3 in 2D is re^2/6 (EQUATIONS.md eq. 15): 0.735 l0^2 at re = 2.1 l0,
  // against 1.388 l0^2 on the lattice. MPS must use the lattice value.
  const double l0 = 1.0;
  const mps::LatticeSums s = mps::lattice_sums(mps::KernelKoshizuka(), 2.1, l0, 2);
  EXPECT_GT(s.lambda, 1.8 * (2.1 * 2.1 / 6.0));
}

}  // namespace
