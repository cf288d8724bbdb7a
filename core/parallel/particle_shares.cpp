#include "parallel/particle_shares.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

namespace {
// Half the way from `bound` to `balanced`, to the nearest unit (a particle, or a block of them),
// and one unit where balanced lies more than half a unit away. Halfway steps rounded down stopped a
// bound that had to move up as much as two units short: for fill_regions' 64 blocks
// (neighbour_search.cpp) a few per cent of its time (commit 36ec8e8's message).
long halfway_step(long bound, double balanced) {
  const double gap = balanced - static_cast<double>(bound);
  const long step = std::lround(gap / 2.0);
  if (step != 0 || std::abs(gap) <= 0.5) return step;
  return gap > 0.0 ? 1 : -1;
}
}  // namespace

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
    std::vector<double> balanced(bound_.begin(), bound_.end());
    int u = 0;
    double before = 0.0;  // time of the ranges before range u
    for (int t = 1; t < threads; ++t) {
      const double target = total * t / threads;
      while (u + 1 < threads && before + busy_[u].seconds < target) before += busy_[u++].seconds;
      const double per_particle = busy_[u].seconds / static_cast<double>(bound_[u + 1] - bound_[u]);
      balanced[t] = static_cast<double>(bound_[u]) + (target - before) / per_particle;
    }
    for (int t = 1; t < threads; ++t) bound_[t] = std::max(bound_[t - 1], bound_[t] + halfway_step(bound_[t], balanced[t]));
  }
  busy_.assign(static_cast<std::size_t>(threads), Clock{});
}

std::pair<long, long> ParticleShares::range(int t, int threads, long n) const {
  if (balanced_for(threads, n)) return {bound_[t], bound_[t + 1]};
  return {n * t / threads, n * (t + 1) / threads};
}

}  // namespace mps
