// The time for a cache line to go from one core to another and back (issue 7): two threads, pinned
// to the first two CPUs the process may use, pass a counter back and forth through one atomic
// variable. Prints the median of 7 trials of 100,000 round trips, in nanoseconds.
//
// Why the benchmark prints it: every barrier, every reduction and every value one thread reads
// that the other wrote costs such trips, so the 2-thread speedup of a small case follows this
// number. On a virtual machine it is the host's placement of the two virtual CPUs (sharing a last-
// level cache or not), which can change while the machine runs.
//
// usage: core_round_trip   (exit 2 where fewer than two CPUs are allowed)
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

namespace {

constexpr int kTrips = 100000;
constexpr int kTrials = 7;

alignas(64) std::atomic<long> ball{0};  // odd: the first thread threw it last; even: the second

bool pin(pthread_t thread, int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(thread, sizeof(set), &set) == 0;
}

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  sched_getaffinity(0, sizeof(set), &set);
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  }
  return cpus;
}

// The mean round trip of kTrips, or a negative number where a thread could not be pinned.
double trial_ns(int first_cpu, int second_cpu) {
  ball.store(-1);
  std::thread partner([] {
    while (ball.load(std::memory_order_acquire) < 0) {  // until both threads are pinned
    }
    for (long i = 0; i < kTrips; ++i) {
      while (ball.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      ball.store(2 * i + 2, std::memory_order_release);
    }
  });
  const bool pinned = pin(partner.native_handle(), second_cpu) && pin(pthread_self(), first_cpu);
  ball.store(0, std::memory_order_release);
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < kTrips; ++i) {
    ball.store(2 * i + 1, std::memory_order_release);
    while (ball.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  partner.join();
  return pinned ? std::chrono::duration<double, std::nano>(stop - start).count() / kTrips : -1.0;
}

}  // namespace

int main() {
  const std::vector<int> cpus = allowed_cpus();
  if (cpus.size() < 2) {
    std::fprintf(stderr, "core_round_trip: cpus: %zu allowed; needs 2\n", cpus.size());
    return 2;
  }
  std::vector<double> trials;
  for (int t = 0; t < kTrials; ++t) {
    trials.push_back(trial_ns(cpus[0], cpus[1]));
    if (trials.back() < 0.0) {
      std::fprintf(stderr, "core_round_trip: cpus %d and %d: a thread could not be pinned to them\n", cpus[0], cpus[1]);
      return 2;
    }
  }
  std::nth_element(trials.begin(), trials.begin() + kTrials / 2, trials.end());
  std::printf("%.0f\n", trials[kTrials / 2]);
  return 0;
}
