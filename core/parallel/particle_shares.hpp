// Where a particle loop cuts the particles among the threads when loops share statically
// (loop_schedule.hpp): contiguous ranges in thread order, one set per loop, each moved at every run
// of its loop toward equal time on the threads (rebalance, from the times of the run before).
// Equal numbers of particles are not equal work: the loops skip all but the fluid (or the fluid
// and walls, or the pressure's unknowns), and a scene's particle order can put more of these in
// one part (a tank's lattice numbered along x with the column at one end: the first half holds
// more of the fluid; the wall rows under the surge lie in the second half). On equal
// shares the other thread waits at the end of each loop; one set for all loops evens out their sum
// but not each loop. The ranges of different loops differ only near their bounds, so most
// particles stay on one thread from loop to loop, their fields in that core's cache. Which
// thread computes a particle never changes how (each result is the particle's own), so the results
// do not depend on the shares.
#pragma once
#include <omp.h>

#include <utility>
#include <vector>

#include "parallel/loop_schedule.hpp"

namespace mps {

class ParticleShares {
 public:
  // Moves each bound halfway toward where the time measured since the last call (add_time) would
  // be equal, the time of each range spread evenly over its particles, to the nearest particle and
  // by at least one where that point lies more than half a particle away; equal numbers where
  // nothing was measured, or n or the team size changed. Halfway: one run's time is noisy, and the
  // work moves with the flow.
  void rebalance(long n, int threads);
  // [first, last) of thread t of a team of `threads` over [0, n): its range when n and the team are
  // those of the last rebalance, else an equal share (a team of another size, as a nested one).
  std::pair<long, long> range(int t, int threads, long n) const;
  // Called by each thread of a team: body(first, last) over the thread's range of [0, n), timed
  // (add_time).
  template <typename Body>
  void run_own_range(long n, Body body) const {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const auto [first, last] = range(t, team, n);
    const double start = omp_get_wtime();
    body(first, last);
    add_time(t, team, n, omp_get_wtime() - start);
  }
  // Thread t of a team of `threads` spent `seconds` on its range of a loop over [0, n) (read by the
  // next rebalance; not counted where range() gave an equal share).
  void add_time(int t, int threads, long n, double seconds) const {
    if (balanced_for(threads, n)) busy_[static_cast<std::size_t>(t)].seconds += seconds;
  }

 private:
  struct alignas(64) Clock {  // one per thread, a cache line each: each thread writes its own
    double seconds = 0.0;
  };
  bool balanced_for(int threads, long n) const {
    return n == bound_.back() && threads + 1 == static_cast<int>(bound_.size());
  }

  std::vector<long> bound_{0, 0};  // thread t's range: bound_[t] .. bound_[t + 1]; bound_.back() = n
  mutable std::vector<Clock> busy_ = std::vector<Clock>(1);
};

// visit(i) for every i in [0, n) on a new team: each thread its range of `shares`, rebalanced first
// and timed for the next run, where loops share statically; else in the chunks OMP_SCHEDULE gives.
// `shares` belongs to the calling loop.
template <typename Visit>
void for_each_particle(ParticleShares& shares, long n, Visit visit) {
  if (loops_share_statically()) {
    shares.rebalance(n, omp_get_max_threads());
#pragma omp parallel
    shares.run_own_range(n, [&](long first, long last) {
      for (long i = first; i < last; ++i) visit(i);
    });
  } else {
#pragma omp parallel for schedule(runtime)
    for (long i = 0; i < n; ++i) visit(i);
  }
}

}  // namespace mps
