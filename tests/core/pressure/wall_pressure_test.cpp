// The wall pressure of Adami et al. (2012, eq. 27, wall at rest): the fluid's hydrostatic field
// continued into the wall, exactly, whatever the weights, and not clipped above the free surface;
// and with the same continuation in the Poisson equation, still water held in equilibrium.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>

#include "lattice_fixture.hpp"
#include "linear_solvers/linear_solver_iterative.hpp"
#include "operators/pressure_gradient.hpp"
#include "pressure/poisson_pressure.hpp"
#include "pressure/poisson_source_divergence.hpp"
#include "pressure/wall_pressure.hpp"
#include "stepping/phase_timer.hpp"

namespace {

class WallPressureTest : public ::testing::TestWithParam<int> {};

TEST_P(WallPressureTest, HydrostaticContinuesTheFluidsFieldIntoTheWall) {
  const int d = GetParam();
  const int up = d - 1;
  const double re = 2.1, rho = 1000.0, g = 9.81;
  LatticeBlock block(d, d == 3 ? 8 : 14, re);
  auto& p = block.particles;
  const double l0 = block.l0;
  const double surface = 0.6 * block.cells * l0;  // fluid below, none above (beyond the side wall)
  for (std::size_t i = 0; i < p.size(); ++i) {
    const mps::Vec3 x = p.position[i];
    const bool wall = x[0] < 2.0 * l0 || x[up] < 2.0 * l0;  // a side wall and a floor, two layers each
    p.type[i] = wall ? mps::ParticleType::wall : x[up] < surface ? mps::ParticleType::fluid : mps::ParticleType::dummy;
    p.pressure[i] = wall ? 12345.0 : rho * g * (surface - x[up]);  // walls start from a wrong value
  }
  mps::Vec3 gravity = mps::Vec3::Zero();
  gravity[up] = -g;
  mps::WallPressureHydrostatic().apply(p, block.neighbours, block.kernel, block.scale(re), rho, gravity);
  int continued = 0, below_zero = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != mps::ParticleType::wall) continue;
    bool has_fluid = false;
    for (std::size_t k = block.neighbours.begin(i); k < block.neighbours.end(i, re * l0); ++k) {
      has_fluid |= p.is_fluid(block.neighbours.neighbour(k));
    }
    const double expected = has_fluid ? rho * g * (surface - p.position[i][up]) : 0.0;
    EXPECT_NEAR(p.pressure[i], expected, 1e-9 * rho * g * surface) << "wall particle " << i;
    continued += has_fluid;
    below_zero += has_fluid && expected < 0.0;
  }
  EXPECT_GT(continued, 10);
  EXPECT_GT(below_zero, 0);  // the side wall above the surface continues the field below zero
}

// Still water in a closed box (two wall layers, two dummy layers on every side) whose pressure is
// referred to one open particle at the top (free-surface flag, p = 0), so that every other fluid
// particle has a full neighbourhood of fluid and walls: there the Laplacian of a linear field is 0 and
// eq. 12 with the moment matrix is its exact gradient. One projection step from rest, u* = dt g, with
// the divergence source (gamma 0) at r^n, the wall pressure of `walls`, then the gradient: the largest
// |g - grad p / rho| over the fluid particles, in units of g. `jitter` > 0 moves every fluid particle
// under the top row off the lattice by up to that many l0 along each axis (a fixed random draw; the
// top row stays, so that no particle rises above the open one into a clipped p < 0), where the first moment
// of a neighbourhood is no longer zero; `hydrostatic_moment` is solver.poisson_moment = hydrostatic.
double largest_residual_acceleration(int d, const mps::WallPressureHydrostatic& walls, double jitter = 0.0,
                                     bool hydrostatic_moment = false) {
  const int up = d - 1;
  const double re = 2.1, rho = 1000.0, g = 9.81, dt = 1e-3;
  LatticeBlock block(d, d == 3 ? 12 : 16, re);
  auto& p = block.particles;
  const double l0 = block.l0;
  const double top = (block.cells - 4.5) * l0;  // the top row of fluid
  const double middle = 0.5 * block.cells * l0;
  std::size_t open = p.size();
  double open_distance = 1e9;
  mps::Vec3 gravity = mps::Vec3::Zero();
  gravity[up] = -g;
  for (std::size_t i = 0; i < p.size(); ++i) {
    int layer = block.cells;  // lattice layers from the nearest face of the box
    for (int a = 0; a < d; ++a) {
      const int k = static_cast<int>(p.position[i][a] / l0);
      layer = std::min({layer, k, block.cells - 1 - k});
    }
    p.type[i] = layer < 2 ? mps::ParticleType::dummy : layer < 4 ? mps::ParticleType::wall : mps::ParticleType::fluid;
    if (p.is_fluid(i)) p.velocity[i] = dt * gravity;  // u* from rest
    double distance = std::abs(p.position[i][up] - top);
    for (int a = 0; a < up; ++a) distance += std::abs(p.position[i][a] - middle + 0.5 * l0);
    if (p.is_fluid(i) && distance < open_distance) open_distance = distance, open = i;
  }
  p.free_surface.assign(p.size(), 0);
  p.free_surface[open] = 1;
  std::mt19937 draw(7);
  std::uniform_real_distribution<double> offset(-jitter * l0, jitter * l0);
  for (std::size_t i = 0; i < p.size() && jitter > 0.0; ++i) {  // the top row stays: none rises above p = 0
    if (!p.is_fluid(i) || p.position[i][up] > top - 0.5 * l0) continue;
    for (int a = 0; a < d; ++a) p.position[i][a] += offset(draw);
  }
  block.neighbours.build(p.position, p.type);
  const mps::OperatorScale scale = block.scale(re);
  const mps::ReferenceScales scales{scale, scale, scale};
  std::fill(p.number_density.begin(), p.number_density.end(), scale.n0);
  const std::vector<double> lambda(p.size(), scale.lambda);
  mps::PhaseTimer timer;
  mps::PoissonOptions options;
  options.at_predicted_positions = false;
  options.warm_start = false;
  options.hydrostatic_moment = hydrostatic_moment;
  mps::PoissonPressure pressure(std::make_unique<mps::PoissonSourceDivergence>(1.0, 0.0),
                                std::make_unique<mps::LinearSolverConjugateGradient>(1e-13, 10000,
                                                                                     mps::Preconditioner::jacobi),
                                options);
  mps::PressureContext context{p,  block.neighbours, block.kernel, scales, lambda, p.velocity, dt, rho, timer,
                               gravity, walls.continues_into_poisson()};
  pressure.compute(context);
  walls.apply(p, block.neighbours, block.kernel, scale, rho, gravity);
  std::vector<mps::Vec3> acceleration;
  mps::GradientStandardCorrected().accelerate(p, block.neighbours, block.kernel, scale, rho, acceleration);
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.is_fluid(i)) largest = std::max(largest, (gravity + acceleration[i]).norm() / g);
  }
  return largest;
}

// With the continuation in the Poisson equation too, the hydrostatic field solves it: every fluid
// particle, the floor row and the corners included, is held to round-off and the solver's tolerance (measured:
// 3e-14 g in 2D and 3D).
TEST_P(WallPressureTest, ContinuedIntoThePoissonEquationStillWaterStaysInEquilibrium) {
  EXPECT_LT(largest_residual_acceleration(GetParam(), mps::WallPressureHydrostatic(true)), 1e-8);
}

// What wall_pressure "hydrostatic" (the continuation for the gradient only) does to still water: the
// Poisson equation's own wall rows (flat inside the wall, the source reading the walls at rest) give a
// fluid pressure that the continuation does not hold, and the fluid next to the walls accelerates at a
// sizeable fraction of g from the first step (measured: 0.32 g in 2D, 0.59 g in 3D; at least 0.1 g
// asserted). It characterises that choice against hydrostatic_poisson above; a change that made the
// two equal (or "hydrostatic" fall back to "solved") would show here.
TEST_P(WallPressureTest, ContinuedForTheGradientOnlyTheFluidByTheWallsAcceleratesAtATenthOfGOrMore) {
  EXPECT_GT(largest_residual_acceleration(GetParam(), mps::WallPressureHydrostatic(false)), 0.1);
}

// Off the lattice (fluid moved by up to 0.1 l0), eq. 14 no longer has the hydrostatic field for a
// solution: the first moments of the neighbourhoods turn rho g into a source, and the solved field's
// gradient leaves the particles accelerating (measured: 0.083 g in 2D, 0.036 g in 3D). With the hydrostatic field's moment
// on the right-hand side (solver.poisson_moment = hydrostatic) it is the solution again, to round-off
// (measured: 9e-15 g, 2e-14 g): eq. 12 with the moment matrix is exact for it on any arrangement.
TEST_P(WallPressureTest, OffTheLatticeTheHydrostaticMomentKeepsStillWaterInEquilibrium) {
  const mps::WallPressureHydrostatic walls(true);
  const double without = largest_residual_acceleration(GetParam(), walls, 0.1, false);
  const double with = largest_residual_acceleration(GetParam(), walls, 0.1, true);
  EXPECT_GT(without, 1e-3);
  EXPECT_LT(with, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, WallPressureTest, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

}  // namespace
