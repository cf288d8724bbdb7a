#include "parallel/team_barrier.hpp"

namespace mps {

namespace {
// About 100 us of polling before a waiter sleeps (build/bin/team_barrier_cost measures it): the
// waits of the 2D dam break's iterations, microseconds, end well within it; a longer wait (a 3D
// phase lasts milliseconds, a descheduled thread a time slice) pays a sleep and a wake, small
// beside it.
constexpr int kSpins = 4000;

void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();  // lets the core's other hyperthread run while this one polls
#endif
}
}  // namespace

void TeamBarrier::wait() {
  const unsigned generation = generation_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
    arrived_.store(0, std::memory_order_relaxed);  // seen before the new generation is
    generation_.store(generation + 1, std::memory_order_seq_cst);
    // A sleeper counted itself before it last read the generation (both sequentially consistent):
    // either it reads the new one, or it is counted here and woken.
    if (sleepers_.load(std::memory_order_seq_cst) > 0) {
      { const std::lock_guard<std::mutex> lock(mutex_); }  // a sleeper is waiting or sees the new generation
      woken_.notify_all();
    }
    return;
  }
  if (!spin_until_passed(generation)) sleep_until_passed(generation);
}

bool TeamBarrier::spin_until_passed(unsigned generation) const {
  for (int spins = 0; spins < kSpins; ++spins) {
    if (generation_.load(std::memory_order_acquire) != generation) return true;
    pause();
  }
  return false;
}

void TeamBarrier::sleep_until_passed(unsigned generation) {
  sleepers_.fetch_add(1, std::memory_order_seq_cst);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    woken_.wait(lock, [&] { return generation_.load(std::memory_order_seq_cst) != generation; });
  }
  sleepers_.fetch_sub(1, std::memory_order_relaxed);
}

}  // namespace mps
