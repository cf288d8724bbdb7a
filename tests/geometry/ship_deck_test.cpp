// The ship-deck green-water case, coarse and short: the surge runs up the bow
// and onto the deck, and no fluid particle passes through a wall (none lost,
// none past the hull's or deckhouse's first wall layer, none outside the tank).
#include <gtest/gtest.h>

#include "build_scene.hpp"
#include "io/case_reader.hpp"
#include "shape_loader.hpp"
#include "stepping/simulation.hpp"

namespace {

TEST(ShipDeck, CoarseShortRunKeepsEveryFluidParticleOutOfTheWalls) {
  mps::CaseRequest request;
  request.path = MPS_CASES_DIR "/ship_deck_green_water/case.json";
  // l0 = 0.03 m is the coarsest that keeps two wall layers tight at the bow's 45 degree corners.
  request.overrides = {"l0=0.03", "time.dt=0.0015", "time.end=0.4"};
  const mps::CaseSpec spec = mps::read_case(request);
  mps::Simulation sim(spec, mps::geometry::build_scene(spec).particles);
  sim.advance_to(spec.time.end);

  std::vector<std::string> warnings;
  const auto& ship = spec.mesh_solids.at(0);
  const mps::geometry::SolidShape hull = mps::geometry::load_shape(
      ship.shape, spec.l0, spec.dimension, (ship.wall_layers + ship.dummy_layers) * spec.l0, warnings);
  const mps::TankSpec& tank = spec.tanks.at(0);
  const auto& p = sim.particles();
  EXPECT_EQ(p.count(mps::ParticleType::lost), 0u);
  std::size_t through_hull = 0, outside_tank = 0;
  double highest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const mps::Vec3& x = p.position[i];
    // On a slanted face the first wall row lies up to l0 deep, so fluid may sit up to that
    // far inside the CAD surface; deeper means it went past the wall layer.
    const mps::geometry::SurfaceProbe at = hull.probe(x);
    if (at.inside && at.distance > spec.l0) ++through_hull;
    // Half a spacing of give: the first fluid row sits l0/2 from the wall's surface.
    for (int a = 0; a < 3; ++a) {
      if (x[a] < tank.min[a] - 0.5 * spec.l0 || (a < 2 && x[a] > tank.max[a] + 0.5 * spec.l0)) {
        ++outside_tank;
        break;
      }
    }
    if (x.x() > 0.2) highest = std::max(highest, x.z());
  }
  EXPECT_EQ(through_hull, 0u);
  EXPECT_EQ(outside_tank, 0u);
  // The water came over the bow: there is fluid on the deck (z = 0.15), aft of the bow.
  EXPECT_GT(highest, 0.15);
}

}  // namespace
