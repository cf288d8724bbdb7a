// Where the particle loops cut the particles among the threads when they share statically
// (loop_schedule.hpp): contiguous ranges in thread order, chosen after each neighbour search so
// that each holds about the same work (balance). Equal numbers of particles are not equal work: a
// loop that skips all but the fluid, on a scene whose particle order puts more of the fluid in one
// half (a tank's lattice numbered along x, the column at one end: 56 % of the fluid in the first
// half at l0 0.012), leaves the other thread waiting at the end of each such loop. Every loop that
// reads the same shares keeps a particle on the same thread, so that the fields it wrote in one loop
// are in its core's cache in the next.
#pragma once
#include <omp.h>

#include <utility>
#include <vector>

#include "loop_schedule.hpp"

namespace mps {

class ParticleShares {
 public:
  // Cuts [0, cost.size()) into `threads` ranges of about equal summed cost (cost >= 0); where
  // everything costs nothing, into equal numbers of particles.
  void balance(const std::vector<long>& cost, int threads);
  // [first, last) of thread t of a team of `threads` over [0, n): its balanced range when n and
  // the team are those balanced for, else an equal share (the shares of an earlier search, or a
  // team of another size, as a nested region has).
  std::pair<long, long> range(int t, int threads, long n) const;

 private:
  long size_ = 0;
  std::vector<long> bound_{0, 0};  // thread t's range: bound_[t] .. bound_[t + 1]
};

// visit(i) for every i in [0, n) on a new team: each thread its range where loops share statically,
// else in the chunks OMP_SCHEDULE gives.
template <typename Visit>
void for_each_particle(const ParticleShares& shares, long n, Visit visit) {
  if (loops_share_statically()) {
#pragma omp parallel
    {
      const auto [first, last] = shares.range(omp_get_thread_num(), omp_get_num_threads(), n);
      for (long i = first; i < last; ++i) visit(i);
    }
  } else {
#pragma omp parallel for schedule(runtime)
    for (long i = 0; i < n; ++i) visit(i);
  }
}

}  // namespace mps
