// The free-surface rules on a lattice block: eq. 31 (pnd_beta) and Lee et al. (2011)'s
// neighbour count, which keeps an interior particle whose n* dips below beta n0.
#include <gtest/gtest.h>

#include <memory>

#include "lattice_fixture.hpp"
#include "stepping/catalogue.hpp"

namespace {

constexpr double kRe = 2.1;  // 12 neighbours on the 2D lattice, 0.85 N0 = 10.2

struct Block {
  LatticeBlock lattice{2, 12, kRe};
  mps::OperatorScale scale = lattice.scale(kRe);
  std::size_t top = 0;       // a particle of the top row, away from the sides
  std::size_t interior = 0;  // one whose whole neighbourhood is inside the block

  Block() {
    auto& p = lattice.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      double n = 0.0;
      for (std::size_t k = lattice.neighbours.begin(i); k < lattice.neighbours.end(i); ++k) {
        n += lattice.kernel.weight(mps::pair_distance(p.position, i, lattice.neighbours.neighbour(k)), scale.re);
      }
      p.number_density[i] = n;
      const mps::Vec3& x = p.position[i];
      if (std::abs(x.x() - 6.5 * lattice.l0) < 1e-9 && std::abs(x.y() - 11.5 * lattice.l0) < 1e-9) top = i;
      if (std::abs(x.x() - 6.5 * lattice.l0) < 1e-9 && std::abs(x.y() - 5.5 * lattice.l0) < 1e-9) interior = i;
    }
  }

  bool flagged(const std::string& rule, std::size_t i) {
    mps::SolverSpec spec;
    spec.free_surface = rule;
    spec.radii.number_density = kRe;
    mps::make_models(spec, lattice.l0, 2).free_surface->flag(lattice.particles, lattice.neighbours, scale);
    return lattice.particles.free_surface[i] != 0;
  }
};

TEST(FreeSurfaceRules, BothFlagTheTopRowAndNotTheInterior) {
  Block b;
  for (const char* rule : {"pnd_beta", "neighbour_count"}) {
    EXPECT_TRUE(b.flagged(rule, b.top)) << rule;
    EXPECT_FALSE(b.flagged(rule, b.interior)) << rule;
  }
}

TEST(FreeSurfaceRules, NeighbourCountKeepsAnInteriorDipBelowBeta) {
  Block b;
  b.lattice.particles.number_density[b.interior] = 0.95 * b.scale.n0;  // below beta = 0.97, full count
  EXPECT_TRUE(b.flagged("pnd_beta", b.interior));
  EXPECT_FALSE(b.flagged("neighbour_count", b.interior));
}

TEST(FreeSurfaceRules, NeighbourCountFlagsLowDensityWhateverTheCount) {
  Block b;
  b.lattice.particles.number_density[b.interior] = 0.79 * b.scale.n0;  // below 0.80 n0
  EXPECT_TRUE(b.flagged("neighbour_count", b.interior));
}

TEST(FreeSurfaceRules, NeighbourCountFlagsAFewNeighboursBelowBeta) {
  Block b;
  b.lattice.particles.number_density[b.top] = 0.90 * b.scale.n0;  // 8 neighbours of 12
  EXPECT_TRUE(b.flagged("neighbour_count", b.top));
  b.lattice.particles.number_density[b.top] = 0.98 * b.scale.n0;  // above beta: never surface
  EXPECT_FALSE(b.flagged("neighbour_count", b.top));
}

}  // namespace
