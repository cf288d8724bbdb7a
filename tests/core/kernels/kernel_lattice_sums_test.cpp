// n0 and lambda of every kernel (eqs. 3-7) as lattice sums, checked against a sum written
// another way (one quadrant with multiplicities), and their approach to the continuum
// integrals of eq. 15 as re/l0 grows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "kernels/reference_values.hpp"
#include "stepping/catalogue.hpp"

namespace {

const char* const kKernels[] = {"koshizuka", "gaussian", "lee", "shakibaeinia", "cubic_spline"};

// The independent computation: only lattice points with non-negative coordinates, each
// counted as often as its sign variants occur (2 per non-zero coordinate).
mps::LatticeSums quadrant_sums(const mps::Kernel& w, double re, double l0, int d) {
  const int m = static_cast<int>(re / l0) + 1;
  double n0 = 0.0, r2w = 0.0;
  for (int a = 0; a <= m; ++a)
    for (int b = 0; b <= m; ++b)
      for (int c = 0; c <= (d == 3 ? m : 0); ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        const double r = l0 * std::sqrt(double(a * a + b * b + c * c));
        if (r >= re) continue;
        const double copies = (a ? 2 : 1) * (b ? 2 : 1) * (c ? 2 : 1);
        n0 += copies * w.weight(r, re);
        r2w += copies * r * r * w.weight(r, re);
      }
  return {n0, r2w / n0};
}

// Eq. 15 as integrals over the ball of radius re (Simpson's rule in r): n0 = int w dV / l0^d
// (particles per volume l0^-d), lambda = int w r^2 dV / int w dV.
mps::LatticeSums continuum(const mps::Kernel& w, double re, double l0, int d) {
  const int steps = 20000;
  const double h = re / steps;
  double iw = 0.0, ir2w = 0.0;
  for (int s = 0; s <= steps; ++s) {
    const double r = s * h;
    const double weight = (s == 0 || s == steps) ? 1.0 : (s % 2 ? 4.0 : 2.0);
    const double shell = d == 3 ? 4.0 * M_PI * r * r : 2.0 * M_PI * r;
    const double f = r > 0.0 ? w.weight(r, re) * shell : 0.0;  // the shell factor tames r = 0
    iw += weight * f;
    ir2w += weight * f * r * r;
  }
  iw *= h / 3.0;
  ir2w *= h / 3.0;
  return {iw / std::pow(l0, d), ir2w / iw};
}

struct Case {
  std::string kernel;
  int dimension;
};

class KernelLatticeSums : public ::testing::TestWithParam<Case> {};

TEST_P(KernelLatticeSums, AgreeWithAnIndependentQuadrantSum) {
  const auto [name, d] = GetParam();
  const auto kernel = mps::make_kernel(name, d);
  const double l0 = 0.012;
  for (double re : {2.1, 3.1, 4.0}) {
    const mps::LatticeSums s = mps::lattice_sums(*kernel, re * l0, l0, d);
    const mps::LatticeSums q = quadrant_sums(*kernel, re * l0, l0, d);
    EXPECT_GT(s.n0, 0.0);
    EXPECT_NEAR(s.n0, q.n0, 1e-12 * q.n0) << name << " re = " << re;
    EXPECT_NEAR(s.lambda, q.lambda, 1e-12 * q.lambda) << name << " re = " << re;
    // lambda is a mean of r^2 over neighbours inside re: between l0^2 and re^2.
    EXPECT_GE(s.lambda, l0 * l0);
    EXPECT_LT(s.lambda, re * re * l0 * l0);
  }
}

TEST_P(KernelLatticeSums, ApproachTheContinuumIntegralsAsTheRadiusGrows) {
  const auto [name, d] = GetParam();
  const auto kernel = mps::make_kernel(name, d);
  const double l0 = 1.0;
  double gap_n0[3], gap_lambda[3];
  const double radii[3] = {2.1, 4.0, 8.0};
  for (int k = 0; k < 3; ++k) {
    const mps::LatticeSums s = mps::lattice_sums(*kernel, radii[k], l0, d);
    const mps::LatticeSums c = continuum(*kernel, radii[k], l0, d);
    gap_n0[k] = (s.n0 - c.n0) / c.n0;
    gap_lambda[k] = (s.lambda - c.lambda) / c.lambda;
  }
  std::printf("[gap lattice-continuum] %-13s %dD  n0: %+7.2f%% %+7.2f%% %+7.2f%%  lambda: %+7.2f%% %+7.2f%% %+7.2f%%"
              "  (re = 2.1, 4, 8 l0)\n",
              name.c_str(), d, 100 * gap_n0[0], 100 * gap_n0[1], 100 * gap_n0[2], 100 * gap_lambda[0],
              100 * gap_lambda[1], 100 * gap_lambda[2]);
  // The lattice sum is a Riemann sum of the integral with cells l0^d, missing the self cell:
  // its error falls at least as fast as l0/re (first order: the singular kernel 3 in 2D,
  // whose self cell holds a share ~ l0/re of int w dA), so doubling re from 4 to 8 l0 at
  // least nearly halves it (ratio < 0.6), and the gap shrinks steadily from 2.1 l0.
  for (const double* gap : {gap_n0, gap_lambda}) {
    EXPECT_LT(std::abs(gap[1]), std::abs(gap[0])) << name;
    EXPECT_LT(std::abs(gap[2]), 0.6 * std::abs(gap[1])) << name;
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const char* k : kKernels)
    for (int d : {2, 3}) cases.push_back({k, d});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryKernel, KernelLatticeSums, ::testing::ValuesIn(all_cases()),
                         [](const auto& info) { return info.param.kernel + "_" + std::to_string(info.param.dimension) + "D"; });

TEST(KernelShapes, AreContinuousAndVanishAtTheRadius) {
  for (const char* name : kKernels) {
    const auto kernel = mps::make_kernel(name, 2);
    const double re = 1.0;
    EXPECT_NEAR(kernel->weight(re * (1 - 1e-9), re), 0.0, 1e-6) << name;
    EXPECT_EQ(kernel->weight(re, re), 0.0) << name;
    // The derivative matches a centred difference of the weight (eqs. 20, 26 rely on it).
    for (double r : {0.3, 0.5 + 1e-3, 0.7}) {
      const double h = 1e-6;
      const double fd = (kernel->weight(r + h, re) - kernel->weight(r - h, re)) / (2 * h);
      const double fd2 = (kernel->derivative(r + h, re) - kernel->derivative(r - h, re)) / (2 * h);
      EXPECT_NEAR(kernel->derivative(r, re), fd, 1e-5 * (1 + std::abs(fd))) << name << " r = " << r;
      EXPECT_NEAR(kernel->second_derivative(r, re), fd2, 1e-4 * (1 + std::abs(fd2))) << name << " r = " << r;
    }
  }
}

TEST(KernelShapes, CubicSplineIntegratesToOneIn2DAnd3D) {
  // Eq. 9 with the prefactors of eq. 7 (EQUATIONS.md): int w dV = 1.
  for (int d : {2, 3}) {
    const auto kernel = mps::make_kernel("cubic_spline", d);
    EXPECT_NEAR(continuum(*kernel, 0.7, 1.0, d).n0, 1.0, 1e-6) << d << "D";
  }
}

// The search stores a particle's weights with one weights() call: the same numbers, bit for bit,
// as weight() at each distance, inside the radius, at it and beyond.
TEST(KernelShapes, BatchWeightsAreThePointwiseWeights) {
  const double re = 0.0372;
  const std::vector<double> r = {0.0, 1e-5, 0.004, 0.012, 0.0186, 0.02, 0.0371, re, 0.05};
  for (int d : {2, 3}) {
    for (const char* name : kKernels) {
      const auto kernel = mps::make_kernel(name, d);
      std::vector<double> w(r.size(), -1.0);
      kernel->weights(r.data(), r.size(), re, w.data());
      for (std::size_t k = 0; k < r.size(); ++k) EXPECT_EQ(w[k], kernel->weight(r[k], re)) << name << " r = " << r[k];
    }
  }
}

}  // namespace
