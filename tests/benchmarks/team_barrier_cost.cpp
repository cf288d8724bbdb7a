// The cost of one barrier on 1 and 2 threads (issue 7): OpenMP's barrier (libgomp) against
// mps::TeamBarrier (core/parallel/team_barrier.hpp), the fastest of 5 trials of 100,000 barriers each, in
// nanoseconds a barrier. The conjugate gradient waits at eight barriers an iteration. Then how long
// a TeamBarrier waiter polls before it sleeps: one thread waits while the other sleeps 20 ms before
// it arrives, and the waiter's own CPU time over the wait is its polling (the median of 5).
//
// usage: team_barrier_cost
#include <omp.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "parallel/team_barrier.hpp"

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

double thread_cpu_us() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e6 + static_cast<double>(now.tv_nsec) * 1e-3;
}

double polling_before_sleep_us() {
  std::vector<double> polled;
  for (int trial = 0; trial < kTrials; ++trial) {
    mps::TeamBarrier barrier(2);
    double cpu = 0.0;
#pragma omp parallel num_threads(2)
    {
      if (omp_get_thread_num() == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        barrier.wait();
      } else {
        const double start = thread_cpu_us();
        barrier.wait();
        cpu = thread_cpu_us() - start;
      }
    }
    polled.push_back(cpu);
  }
  std::sort(polled.begin(), polled.end());
  return polled[polled.size() / 2];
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
  std::printf("\na TeamBarrier waiter polls %.0f us of CPU time before it sleeps\n", polling_before_sleep_us());
  return 0;
}
