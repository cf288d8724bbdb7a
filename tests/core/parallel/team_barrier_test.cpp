// mps::TeamBarrier (core/parallel/team_barrier.hpp) orders the memory of a team as a barrier must: in each
// of many rounds every thread writes its slot, waits, reads every slot (each must hold this
// round's value), and waits again before the next write. Also with more threads than this
// machine's two CPUs, where a waiter must give up its CPU for the others to arrive.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "parallel/team_barrier.hpp"

namespace {

// The reads, over all rounds and threads, that did not see the round's value.
int stale_reads(int threads, int rounds) {
  std::vector<int> slot(threads, -1);
  std::vector<int> stale(threads, 0);
  mps::TeamBarrier barrier(threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    for (int round = 0; round < rounds; ++round) {
      slot[t] = round;
      barrier.wait();
      for (int u = 0; u < threads; ++u) stale[t] += slot[u] != round;
      barrier.wait();
    }
  }
  int total = 0;
  for (const int s : stale) total += s;
  return total;
}

TEST(TeamBarrier, one_thread_passes_straight_through) { EXPECT_EQ(stale_reads(1, 1000), 0); }

TEST(TeamBarrier, two_threads_see_each_others_writes_every_round) { EXPECT_EQ(stale_reads(2, 100000), 0); }

TEST(TeamBarrier, more_threads_than_cpus_still_meet_every_round) { EXPECT_EQ(stale_reads(5, 2000), 0); }

}  // namespace
