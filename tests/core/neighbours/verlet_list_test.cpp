// The Verlet list (issue 27): the pairs and weights a build() gives from a list kept over several
// moves are those of a search at each build (skin 0), bit for bit and in the same order (each
// radius's pairs first: end(i, re)), and the Verlet list holds them all (candidates), with
// particles lost on the way, a particle crossing the others, and after invalidate() (a restored
// checkpoint).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "kernels/kernel_koshizuka.hpp"
#include "neighbours/neighbour_search.hpp"

namespace {

constexpr double kL0 = 0.01;

// A jittered lattice of side `cells` in a box of twice that, so that particles can leave it.
mps::Particles cloud(int dimension, int cells, std::mt19937& random) {
  std::uniform_real_distribution<double> jitter(-0.2 * kL0, 0.2 * kL0);
  mps::Particles p;
  p.dimension = dimension;
  const int nz = dimension == 3 ? cells : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i) {
        const mps::Vec3 x((i + 0.5 * cells) * kL0 + jitter(random), (j + 0.5 * cells) * kL0 + jitter(random),
                          dimension == 3 ? (k + 0.5 * cells) * kL0 + jitter(random) : 0.0);
        const mps::ParticleType type = (i + j) % 7 == 0   ? mps::ParticleType::wall
                                       : (i + j) % 7 == 3 ? mps::ParticleType::dummy
                                                          : mps::ParticleType::fluid;
        p.add(x, mps::Vec3::Zero(), type);
      }
  return p;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_pairs(const mps::NeighbourSearch& kept, const mps::NeighbourSearch& fresh,
                       const mps::Particles& p, const mps::Kernel& kernel, const std::vector<double>& radii) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(kept.end(i) - kept.begin(i), fresh.end(i) - fresh.begin(i)) << "particle " << i;
    for (std::size_t a = 0; a < kept.end(i) - kept.begin(i); ++a) {
      ASSERT_EQ(kept.neighbour(kept.begin(i) + a), fresh.neighbour(fresh.begin(i) + a)) << "particle " << i;
    }
  }
  // Each radius's pairs come first in the row: those before end(i, re) are the ones closer than re.
  for (const double re : radii) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t k = kept.begin(i); k < kept.end(i); ++k) {
        const bool closer = mps::pair_distance(p.position, i, kept.neighbour(k)) < re;
        ASSERT_EQ(k < kept.end(i, re), closer) << "particle " << i << ", radius " << re;
      }
    }
  }
  for (const double re : radii) {
    const mps::PairWeights wk = kept.weights(kernel, re), wf = fresh.weights(kernel, re);
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(kept.end(i, re) - kept.begin(i), fresh.end(i, re) - fresh.begin(i)) << "particle " << i;
      for (std::size_t a = 0; a < kept.end(i, re) - kept.begin(i); ++a) {
        ASSERT_TRUE(same_bits(wk(p.position, i, kept.begin(i) + a), wf(p.position, i, fresh.begin(i) + a)));
      }
    }
  }
}

// Every pair of a search at these positions is among the Verlet list's candidates.
void expect_candidates_hold_the_pairs(const mps::PairRows& candidates, const mps::NeighbourSearch& fresh,
                                      const mps::Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t k = fresh.begin(i); k < fresh.end(i); ++k) {
      bool found = false;
      for (std::size_t c = candidates.begin(i); c < candidates.end(i); ++c) found |= candidates.neighbour(c) == fresh.neighbour(k);
      ASSERT_TRUE(found) << "particle " << i << ", neighbour " << fresh.neighbour(k);
    }
  }
}

void moves_keep_the_pairs_of_a_search(int dimension, int cells, double re_over_l0) {
  std::mt19937 random(27);
  mps::Particles p = cloud(dimension, cells, random);
  const mps::KernelKoshizuka kernel;
  const double re = re_over_l0 * kL0;
  const std::vector<double> radii{re, 0.75 * re};
  const mps::Vec3 box = mps::Vec3::Constant(2.0 * cells * kL0);
  mps::NeighbourSearch kept, fresh;
  kept.configure(mps::Vec3::Zero(), box, re, dimension, 0.5 * kL0);
  fresh.configure(mps::Vec3::Zero(), box, re, dimension);
  kept.use_radii(kernel, radii);
  fresh.use_radii(kernel, radii);
  std::normal_distribution<double> step(0.0, 0.01 * kL0);
  // A jet particle crossing the cloud at 0.12 l0 a move, from its left edge, mid-height: it meets
  // particles that were beyond radius + skin at the last search, the case the half-skin rule is for.
  std::size_t jet = p.size();
  for (std::size_t i = 6; i < p.size(); ++i) {
    const bool mid = std::abs(p.position[i].y() - 1.0 * cells * kL0) < kL0;
    if (p.type[i] == mps::ParticleType::fluid && mid && i % 97 >= 60 &&
        (jet == p.size() || p.position[i].x() < p.position[jet].x())) {
      jet = i;
    }
  }
  ASSERT_LT(jet, p.size());
  for (int move = 0; move < 60; ++move) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != mps::ParticleType::fluid) continue;
      for (int a = 0; a < dimension; ++a) p.position[i][a] += step(random);
      if (i % 97 == static_cast<std::size_t>(move)) p.type[i] = mps::ParticleType::lost;  // some leave
    }
    p.position[jet].x() += 0.12 * kL0;
    if (move == 1) p.position[3] = mps::Vec3::Constant(1e3);  // far outside, and lost
    if (move == 1) p.type[3] = mps::ParticleType::lost;
    if (move == 40) kept.invalidate();
    kept.build(p.position, p.type);
    fresh.build(p.position, p.type);
    expect_same_pairs(kept, fresh, p, kernel, radii);
    if (move % 3 == 2) {
      // The collision step reads the Verlet list where the particles stand (r*): the jet moved on by
      // more than the skin less what it may have moved since the search, on copies of the lists.
      mps::Particles at_r_star = p;
      at_r_star.position[jet].x() += 0.3 * kL0;
      mps::NeighbourSearch verlet = kept, search = fresh;
      verlet.update_verlet_list(at_r_star.position, at_r_star.type);
      search.build(at_r_star.position, at_r_star.type);
      expect_candidates_hold_the_pairs(verlet.candidates(), search, at_r_star);
    }
  }
  EXPECT_EQ(fresh.searches(), fresh.builds());
  EXPECT_GT(kept.searches(), 1);                    // the moves add up to half the skin now and then
  EXPECT_LT(kept.searches(), kept.builds() / 2);    // but most builds reuse the list
}

TEST(VerletList, TwoDimensionalMovesKeepThePairsOfASearchAtEachBuild) { moves_keep_the_pairs_of_a_search(2, 20, 2.1); }

TEST(VerletList, ThreeDimensionalMovesKeepThePairsOfASearchAtEachBuild) { moves_keep_the_pairs_of_a_search(3, 8, 3.1); }

// A dummy particle has no pairs of its own (no operator sums over them) but is in the rows of the
// fluid and wall particles near it, at every radius.
TEST(NeighbourRows, DummiesHaveNoRowsButAreNeighbours) {
  std::mt19937 random(28);
  const mps::Particles p = cloud(2, 12, random);
  const mps::KernelKoshizuka kernel;
  const double re = 2.1 * kL0;
  mps::NeighbourSearch search;
  search.configure(mps::Vec3::Zero(), mps::Vec3::Constant(24 * kL0), re, 2, 0.5 * kL0);
  search.use_radii(kernel, {re, 0.75 * re});
  search.build(p.position, p.type);
  std::size_t dummies_listed = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] == mps::ParticleType::dummy) {
      EXPECT_EQ(search.end(i), search.begin(i)) << "dummy " << i;
      EXPECT_EQ(search.end(i, 0.75 * re), search.begin(i)) << "dummy " << i;
      EXPECT_EQ(search.candidates().end(i), search.candidates().begin(i)) << "dummy " << i;
      continue;
    }
    std::size_t near_dummies = 0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      near_dummies += p.type[j] == mps::ParticleType::dummy && j != i && mps::pair_distance(p.position, i, j) < re;
    }
    std::size_t listed = 0;
    for (std::size_t k = search.begin(i); k < search.end(i); ++k) listed += p.type[search.neighbour(k)] == mps::ParticleType::dummy;
    EXPECT_EQ(listed, near_dummies) << "particle " << i;
    dummies_listed += listed;
  }
  EXPECT_GT(dummies_listed, 0u);
}

}  // namespace
