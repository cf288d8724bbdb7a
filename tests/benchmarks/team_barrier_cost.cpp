// The cost of one barrier on 1 and 2 threads (issue 7): OpenMP's barrier (libgomp) against
// mps::TeamBarrier (core/team_barrier.hpp), the fastest of 5 trials of 100,000 barriers each, in
// nanoseconds a barrier. The conjugate gradient waits at eight barriers an iteration.
//
// usage: team_barrier_cost
#include <omp.h>

#include <algorithm>
#include <cstdio>

#include "team_barrier.hpp"

namespace {

constexpr int kBarriers = 100000;
constexpr int kTrials = 5;

template <typename Wait>
double fastest_ns(int threads, Wait wait) {
  double best = 1e300;
  for (int trial = 0; trial < kTrials; ++trial) {
    const double start = omp_get_wtime();
#pragma omp parallel num_threads(threads)
    for (int k = 0; k < kBarriers; ++k) wait();
    best = std::min(best, (omp_get_wtime() - start) / kBarriers * 1e9);
  }
  return best;
}

}  // namespace

int main() {
  std::printf("| threads | OpenMP barrier [ns] | TeamBarrier [ns] |\n|---|---|---|\n");
  for (const int threads : {1, 2}) {
    const double openmp = fastest_ns(threads, [] {
#pragma omp barrier
    });
    mps::TeamBarrier barrier(threads);
    const double team = fastest_ns(threads, [&] { barrier.wait(); });
    std::printf("| %d | %.0f | %.0f |\n", threads, openmp, team);
  }
  return 0;
}
