// The particle loops' thread shares (particle_shares.hpp): equal before anything is measured, moved
// halfway to equal time at each rebalance, converging to the equal-work cut of an uneven load, and
// every particle visited once whatever the shares.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "parallel/particle_shares.hpp"

namespace {

// The time of particles [first, last) where those below `cut` cost `below` each, the others `above`.
double two_rate_cost(long first, long last, long cut, double below, double above) {
  double sum = 0.0;
  for (long i = first; i < last; ++i) sum += i < cut ? below : above;
  return sum;
}

// `runs` rebalances of n particles on `threads`, each given the time its ranges would take at the
// two rates; then one more, whose shares the caller reads.
void balance_two_rates(mps::ParticleShares& shares, long n, int threads, int runs, long cut, double below,
                       double above) {
  for (int run = 0; run < runs; ++run) {
    shares.rebalance(n, threads);
    for (int t = 0; t < threads; ++t) {
      const auto [first, last] = shares.range(t, threads, n);
      shares.add_time(t, threads, n, two_rate_cost(first, last, cut, below, above));
    }
  }
  shares.rebalance(n, threads);
}

TEST(ParticleShares, EqualNumbersBeforeAnyTimeIsMeasured) {
  mps::ParticleShares shares;
  shares.rebalance(101, 2);
  EXPECT_EQ(shares.range(0, 2, 101), std::make_pair(0L, 50L));
  EXPECT_EQ(shares.range(1, 2, 101), std::make_pair(50L, 101L));
}

// Bounds 0 | 50 | 100, thread 0 three times as long: equal time lies where 2 of its 3 s are spent,
// a third of the way from 50 down (particle 33.3, its 3 s spread evenly over 50 particles), and the
// bound moves halfway there, to the nearest particle: (50 + 33.3) / 2 = 41.7, so 42.
TEST(ParticleShares, MovesHalfwayTowardEqualTime) {
  mps::ParticleShares shares;
  shares.rebalance(100, 2);
  shares.add_time(0, 2, 100, 3.0);
  shares.add_time(1, 2, 100, 1.0);
  shares.rebalance(100, 2);
  EXPECT_EQ(shares.range(0, 2, 100), std::make_pair(0L, 42L));
  EXPECT_EQ(shares.range(1, 2, 100), std::make_pair(42L, 100L));
}

// Coarse units, as fill_regions' 64 blocks: units below 32 cost 1, the others 1.13, so equal time
// (34.08 of 68.16) lies at unit 33.84. From 32, halfway steps truncated toward the bound stopped
// at once (32 + 1.84 / 2 truncated is 32, 12 % apart); the bound must reach the unit nearest the
// cut, 34 (34.26 against 33.90).
TEST(ParticleShares, ReachesTheUnitNearestTheEqualWorkCut) {
  mps::ParticleShares shares;
  balance_two_rates(shares, 64, 2, 10, 32, 1.0, 1.13);
  EXPECT_EQ(shares.range(0, 2, 64).second, 34);
}

// Particles below 500 cost 3, the others 1 (total 2000): on two threads the equal-work cut is at
// 333 (1000 = 3 x 333.3), on three at 222 and 444 (667 and 1333 = 3 x 444.4). Rebalanced with the cost each
// range would take, the bounds come within a particle or two of those after 20 runs.
TEST(ParticleShares, ConvergesToTheEqualWorkCut) {
  const long n = 1000;
  for (const int threads : {2, 3}) {
    mps::ParticleShares shares;
    balance_two_rates(shares, n, threads, 20, 500, 3.0, 1.0);
    if (threads == 2) {
      EXPECT_NEAR(shares.range(0, 2, n).second, 333, 2);
    } else {
      EXPECT_NEAR(shares.range(0, 3, n).second, 222, 2);
      EXPECT_NEAR(shares.range(1, 3, n).second, 444, 2);
    }
  }
}

// A team of another size, or another count of particles, gets equal shares, and its times are not
// taken for the balanced team's.
TEST(ParticleShares, AnotherTeamOrCountGetsEqualShares) {
  mps::ParticleShares shares;
  shares.rebalance(100, 2);
  shares.add_time(0, 2, 100, 3.0);
  shares.add_time(1, 2, 100, 1.0);
  shares.rebalance(100, 2);  // bound at 42
  EXPECT_EQ(shares.range(1, 3, 100), std::make_pair(33L, 66L));
  EXPECT_EQ(shares.range(0, 2, 90), std::make_pair(0L, 45L));
  shares.add_time(0, 1, 100, 9.0);  // a one-thread team: ignored
  shares.add_time(0, 2, 100, 1.0);
  shares.add_time(1, 2, 100, 1.0);
  shares.rebalance(100, 2);  // equal times: the bound stays
  EXPECT_EQ(shares.range(0, 2, 100), std::make_pair(0L, 42L));
}

// Each index once, on two threads, with balanced shares and with dynamic chunks.
TEST(ParticleShares, ForEachParticleVisitsEveryIndexOnce) {
  const int before = omp_get_max_threads();
  omp_sched_t kind;
  int chunk;
  omp_get_schedule(&kind, &chunk);
  omp_set_num_threads(2);
  for (const omp_sched_t schedule : {omp_sched_static, omp_sched_dynamic}) {
    omp_set_schedule(schedule, schedule == omp_sched_static ? 0 : 7);
    mps::ParticleShares shares;
    std::vector<int> visits(1001, 0);
    for (int run = 0; run < 5; ++run) {
      mps::for_each_particle(shares, 1001, [&](long i) {
        ++visits[i];
        for (volatile int k = 0; k < (i < 300 ? 200 : 10); ++k) {
        }
      });
    }
    for (std::size_t i = 0; i < visits.size(); ++i) EXPECT_EQ(visits[i], 5) << "particle " << i;
  }
  omp_set_schedule(kind, chunk);
  omp_set_num_threads(before);
}

}  // namespace
