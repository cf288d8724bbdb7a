// A barrier for the threads of one OpenMP team, for the conjugate gradient's eight barriers an
// iteration. libgomp's barrier ends with a futex wake system call by the last thread to arrive,
// even where no thread sleeps (gcc 12, config/linux/bar.c): about 1 us a barrier on this machine's
// virtualised CPUs, on one thread too, against 0.4 us for the one cache-line round trip that a
// barrier of two threads needs (build/bin/team_barrier_cost). Here the last thread to arrive
// bumps a generation counter that the others poll; a waiter that has polled for about 100 us (a
// long phase, or a thread descheduled where there are more threads than CPUs, as when tests run
// side by side) sleeps on a condition variable instead, and only then does the last thread make a
// system call, to wake it.
// Acquire and release order the threads' memory as the OpenMP barrier's flush does: what a thread
// wrote before wait() is seen by every thread after it.
#pragma once
#include <atomic>
#include <condition_variable>
#include <mutex>

namespace mps {

class TeamBarrier {
 public:
  explicit TeamBarrier(int threads) : threads_(threads) {}
  TeamBarrier(const TeamBarrier&) = delete;
  TeamBarrier& operator=(const TeamBarrier&) = delete;
  void wait();

 private:
  bool spin_until_passed(unsigned generation) const;
  void sleep_until_passed(unsigned generation);

  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
  std::atomic<int> sleepers_{0};
  std::mutex mutex_;
  std::condition_variable woken_;
  int threads_;
};

}  // namespace mps
