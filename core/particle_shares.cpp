#include "particle_shares.hpp"

#include <algorithm>

namespace mps {

void ParticleShares::rebalance(long n, int threads) {
  const bool same = balanced_for(threads, n);
  double total = 0.0;
  bool measured = same;
  for (int t = 0; same && t < threads; ++t) {
    total += busy_[t].seconds;
    measured = measured && busy_[t].seconds > 0.0;
  }
  if (!measured) {
    bound_.resize(static_cast<std::size_t>(threads) + 1);
    for (int t = 0; t <= threads; ++t) bound_[t] = n * t / threads;
  } else {
    // Bound t goes where the time before it would be t/T of the total.
    std::vector<long> balanced(bound_);
    int u = 0;
    double before = 0.0;  // time of the ranges before range u
    for (int t = 1; t < threads; ++t) {
      const double target = total * t / threads;
      while (u + 1 < threads && before + busy_[u].seconds < target) before += busy_[u++].seconds;
      const double per_particle = busy_[u].seconds / static_cast<double>(bound_[u + 1] - bound_[u]);
      balanced[t] = bound_[u] + static_cast<long>((target - before) / per_particle);
    }
    for (int t = 1; t < threads; ++t) bound_[t] = std::max(bound_[t - 1], (bound_[t] + balanced[t]) / 2);
  }
  busy_.assign(static_cast<std::size_t>(threads), Clock{});
}

std::pair<long, long> ParticleShares::range(int t, int threads, long n) const {
  if (balanced_for(threads, n)) return {bound_[t], bound_[t + 1]};
  return {n * t / threads, n * (t + 1) / threads};
}

}  // namespace mps
