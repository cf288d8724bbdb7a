// The viscous Laplacians (eqs. 14, 20, 21) on a lattice: the raw lattice values of the
// EQUATIONS.md tables, the calibrated operators exact to round-off on quadratic fields in 2D and 3D,
// on a randomly perturbed lattice an error that falls as the radius grows (with its table), and the
// same sums from the Verlet list as from the rows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "lattice_fixture.hpp"
#include "operators/viscous_laplacian.hpp"
#include "stepping/catalogue.hpp"

namespace {

struct Form {
  std::string laplacian;
  std::string kernel;  // the kernel of the operator's paper, and a smooth one for eq. 20
  std::vector<double> radii;
};

// Eq. 20 with kernel 3 jumps at re (w'' = 2 re/r^3 there): at re = 4.0 l0, where lattice
// points lie exactly on the radius, rounding decides whether they count, so kernel 3 is tested
// at radii off the lattice distances and eq. 20 at 4.0 l0 with the smooth kernel 5.
const Form kForms[] = {{"standard", "koshizuka", {2.1, 3.1, 4.0}},
                       {"khayyer_gotoh", "koshizuka", {2.1, 3.1, 3.9}},
                       {"khayyer_gotoh", "lee", {2.1, 3.1, 4.0}},
                       {"xu_jin", "shakibaeinia", {2.1, 3.1, 4.0}}};

std::unique_ptr<mps::PairSumLaplacian> make_laplacian(const std::string& name) {
  if (name == "khayyer_gotoh") return std::make_unique<mps::LaplacianKhayyerGotoh>();
  if (name == "xu_jin") return std::make_unique<mps::LaplacianXuJin>();
  return std::make_unique<mps::LaplacianStandard>();
}

// u = (x^2, x y + y^2, 0) has lap u = (2, 2, 0). Returns per interior particle the larger
// relative error of the two components.
std::vector<double> relative_errors(const Form& form, int d, double re, double jitter, unsigned seed) {
  LatticeBlock block(d, d == 3 ? 12 : 22, re);
  if (jitter > 0.0) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> offset(-jitter * block.l0, jitter * block.l0);
    for (auto& x : block.particles.position)
      for (int a = 0; a < d; ++a) x[a] += offset(random);
    block.neighbours.build(block.particles.position, block.particles.type);
  }
  // Centred on the block: no operator here is first-order consistent on disordered particles,
  // so the error there grows with |grad u|, which the centring keeps small.
  const mps::Vec3 centre = mps::Vec3::Constant(0.5 * block.cells * block.l0);
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    const mps::Vec3 x = block.particles.position[i] - centre;
    block.particles.velocity[i] = mps::Vec3(x.x() * x.x(), x.x() * x.y() + x.y() * x.y(), 0.0);
  }
  const auto kernel = mps::make_kernel(form.kernel, d);
  const auto laplacian = make_laplacian(form.laplacian);
  laplacian->calibrate(*kernel, re * block.l0, block.l0, d);  // on the unperturbed lattice
  const auto sums = mps::lattice_sums(*kernel, re * block.l0, block.l0, d);
  std::vector<mps::Vec3> lap;
  laplacian->apply(block.particles, block.neighbours, *kernel, {re * block.l0, sums.n0, sums.lambda},
                   mps::PairSource::rows, lap);
  std::vector<double> errors;
  for (std::size_t i = 0; i < block.particles.size(); ++i) {
    if (!block.interior(i, re + 0.2)) continue;
    errors.push_back(std::max(std::abs(lap[i].x() - 2.0), std::abs(lap[i].y() - 2.0)) / 2.0);
  }
  return errors;
}

class LaplacianForms : public ::testing::TestWithParam<int> {};

// Exact by construction: each operator is calibrated so that lap(x^2) = 2 on this lattice, the xy term
// sums to zero by the lattice's mirror symmetry and y^2 equals x^2 by its symmetry under x <-> y. What is
// left is round-off: sums of about 10^2 (2D) to 10^3 (3D) pair terms, each up to 10^2 times the result
// (|x| ~ 10 l0 from the centre). Measured at most 6e-13 (xu_jin, 2D, 2.1 l0), most below 1e-13; the
// largest calibration error the 2 % bound let through would be 1e10 times this one.
constexpr double kRoundOff = 1e-11;

TEST_P(LaplacianForms, AreExactToRoundOffOnQuadraticFieldsOfTheLattice) {
  const int d = GetParam();
  for (const Form& form : kForms) {
    for (double re : form.radii) {
      const auto errors = relative_errors(form, d, re, 0.0, 0);
      ASSERT_FALSE(errors.empty());
      for (double e : errors) EXPECT_LT(e, kRoundOff) << form.laplacian << " re = " << re;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, LaplacianForms, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

struct RawValue {
  Form form;
  int d;
  double re;
  double value;  // lap(x^2) uncalibrated, EQUATIONS.md (two decimals); exact is 2
};

TEST(LaplacianForms, RawLatticeValuesMatchTheEquationSheet) {
  const RawValue table[] = {
      {kForms[1], 2, 2.1, 4.25}, {kForms[1], 2, 3.1, 3.71}, {kForms[1], 2, 4.0, 3.35},
      {kForms[1], 3, 2.1, 2.15}, {kForms[1], 3, 3.1, 2.16}, {kForms[1], 3, 4.0, 2.01},
      {kForms[3], 2, 2.1, 0.56}, {kForms[3], 2, 3.1, 1.41}, {kForms[3], 2, 4.0, 1.64},
  };
  for (const RawValue& t : table) {
    auto laplacian = make_laplacian(t.form.laplacian);
    auto* calibrated = dynamic_cast<mps::LatticeCalibratedLaplacian*>(laplacian.get());
    ASSERT_NE(calibrated, nullptr);
    calibrated->calibrate(*mps::make_kernel(t.form.kernel, t.d), t.re * 0.01, 0.01, t.d);
    EXPECT_NEAR(calibrated->raw_lattice_value(), t.value, 0.0051) << t.form.laplacian << " " << t.d << "D re " << t.re;
  }
}

// Particles moved by a uniform random +-0.1 l0 per coordinate; calibration stays that of the
// initial lattice, as in a run. None of these pair sums is consistent off the lattice: each pair's
// displacement adds an error of zero mean, and a wider neighbourhood averages more of them, so the
// mean error over the interior falls as re grows, for every form in 2D and 3D (measured, seed 17:
// 2D standard 55 -> 16 -> 6 %, xu_jin 1050 -> 223 -> 117 %; 3D standard 11 -> 2.4 -> 1.5 %). A form whose
// scale stopped following re (n0 or lambda of another radius) breaks the order. The table is printed.
TEST(LaplacianForms, ErrorOnAPerturbedLatticeFallsAsTheRadiusGrows) {
  std::printf("[laplacian on a +-0.1 l0 perturbed lattice] relative error of lap(x^2, xy + y^2)\n");
  std::printf("%-14s %-13s %3s %5s %10s %10s\n", "laplacian", "kernel", "d", "re/l0", "mean", "max");
  for (int d : {2, 3}) {
    for (const Form& form : kForms) {
      double previous_mean = std::numeric_limits<double>::infinity();
      for (double re : form.radii) {  // in increasing order
        const auto errors = relative_errors(form, d, re, 0.1, 17);
        double mean = 0.0, worst = 0.0;
        for (double e : errors) mean += e / errors.size(), worst = std::max(worst, e);
        std::printf("%-14s %-13s %3d %5.1f %9.1f%% %9.1f%%\n", form.laplacian.c_str(), form.kernel.c_str(), d, re,
                    100 * mean, 100 * worst);
        EXPECT_LT(mean, previous_mean) << form.laplacian << " " << form.kernel << " " << d << "D re " << re;
        previous_mean = mean;
      }
    }
  }
}

// From the Verlet list (PairSource::verlet_list) each form sums the pairs of the rows: bit for bit
// where the operator's radius is the innermost class (the rows list it by index, as the Verlet list
// does), to round-off where the rows put an inner class first (a sum of about 30 (2D) to 120 (3D)
// terms of up to 1e2 times the result, in another order: 1e-12 is 1e2 above its rounding).
TEST(LaplacianForms, TheVerletListGivesTheSumsOfTheRows) {
  for (int d : {2, 3}) {
    for (const Form& form : kForms) {
      const double l0 = 0.01, inner = 2.1 * l0, outer = 3.1 * l0;
      LatticeBlock block(d, d == 3 ? 10 : 20, 3.1);
      std::mt19937 random(5);
      std::uniform_real_distribution<double> offset(-0.1 * l0, 0.1 * l0);
      for (std::size_t i = 0; i < block.particles.size(); ++i) {
        for (int a = 0; a < d; ++a) block.particles.position[i][a] += offset(random);
        block.particles.velocity[i] = mps::Vec3(offset(random), offset(random), d == 3 ? offset(random) : 0.0) / l0;
      }
      const auto kernel = mps::make_kernel(form.kernel, d);
      mps::NeighbourSearch search;
      search.configure(mps::Vec3::Constant(-l0), mps::Vec3::Constant((block.cells + 1) * l0), outer, d, 0.6 * l0);
      search.use_radii(*kernel, {inner, outer});
      search.build(block.particles.position, block.particles.type);
      for (const double re : {inner, outer}) {
        const auto laplacian = make_laplacian(form.laplacian);
        laplacian->calibrate(*kernel, re, l0, d);
        const auto sums = mps::lattice_sums(*kernel, re, l0, d);
        std::vector<mps::Vec3> from_rows, from_list;
        laplacian->apply(block.particles, search, *kernel, {re, sums.n0, sums.lambda}, mps::PairSource::rows, from_rows);
        laplacian->apply(block.particles, search, *kernel, {re, sums.n0, sums.lambda}, mps::PairSource::verlet_list,
                         from_list);
        for (std::size_t i = 0; i < from_rows.size(); ++i) {
          if (re == inner) {
            ASSERT_EQ(from_rows[i], from_list[i]) << form.laplacian << " " << d << "D particle " << i;
          } else {
            ASSERT_LE((from_rows[i] - from_list[i]).norm(), 1e-12 * from_rows[i].norm())
                << form.laplacian << " " << d << "D particle " << i;
          }
        }
      }
    }
  }
}

}  // namespace
