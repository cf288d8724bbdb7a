#include "particle_shares.hpp"

#include <algorithm>

namespace mps {

void ParticleShares::balance(const std::vector<long>& cost, int threads) {
  size_ = static_cast<long>(cost.size());
  bound_.assign(static_cast<std::size_t>(threads) + 1, size_);
  bound_[0] = 0;
  long total = 0;
  for (const long c : cost) total += c;
  if (total == 0) {
    for (int t = 1; t < threads; ++t) bound_[t] = size_ * t / threads;
    return;
  }
  // Thread t starts at the first particle where the cost before it reaches t/T of the total.
  long before = 0;
  int t = 1;
  for (long i = 0; i < size_ && t < threads; ++i) {
    while (t < threads && before * threads >= total * t) bound_[t++] = i;
    before += cost[i];
  }
}

std::pair<long, long> ParticleShares::range(int t, int threads, long n) const {
  if (n == size_ && threads + 1 == static_cast<int>(bound_.size())) return {bound_[t], bound_[t + 1]};
  return {n * t / threads, n * (t + 1) / threads};
}

}  // namespace mps
