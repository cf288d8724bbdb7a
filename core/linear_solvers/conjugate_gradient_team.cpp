#include "linear_solvers/conjugate_gradient_team.hpp"

#include "parallel/team_barrier.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace mps {

namespace {
// (A v)_i as Eigen's row-major product forms it: one running sum in the row's order. Two terms a
// turn (the same adds in the same order, so the same sums): the loop of one term a turn ran
// slower at some addresses in the library than at others (commit cacfc63's message).
double row_times(const SparseMatrix& a, const Eigen::VectorXd& v, int i) {
  const int* inner = a.innerIndexPtr();
  const double* values = a.valuePtr();
  const double* x = v.data();
  const int end = a.outerIndexPtr()[i + 1];
  double s = 0.0;
  int k = a.outerIndexPtr()[i];
  for (; k + 2 <= end; k += 2) {
    s += values[k] * x[inner[k]];
    s += values[k + 1] * x[inner[k + 1]];
  }
  if (k < end) s += values[k] * x[inner[k]];
  return s;
}

// The threads' shares of one dot product, added in thread order once all are written.
class Shares {
 public:
  explicit Shares(int threads) : share_(threads, 0.0) {}
  void set(int thread, double value) { share_[thread] = value; }
  double sum() const {
    double s = share_[0];
    for (std::size_t t = 1; t < share_.size(); ++t) s += share_[t];
    return s;
  }

 private:
  std::vector<double> share_;
};
}  // namespace

SolveStats conjugate_gradient_team(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                   const TwoLevelAggregationPreconditioner& m, double tolerance, int max_iterations) {
  const long n = a.rows();
  Eigen::VectorXd residual(n), p(n), z(n), tmp(n);
  const int team = omp_get_max_threads();
  m.prepare_team(team);
  // One Shares per dot product: each is written once an iteration, with barriers between a read and
  // the next write.
  Shares rhs_norm2_shares(team), residual_norm2_shares(team), rz_shares(team), pq_shares(team);
  SolveStats stats;
  std::optional<TeamBarrier> team_barrier;
#pragma omp parallel num_threads(team)
  {
#pragma omp single
    team_barrier.emplace(omp_get_num_threads());  // published by the single's own barrier
    TeamBarrier& barrier = *team_barrier;
    const int t = omp_get_thread_num();
    const std::vector<int> starts = m.block_starts(omp_get_num_threads());
    const int begin = starts[t], size = starts[t + 1] - starts[t];
    const auto own = [&](Eigen::VectorXd& v) { return v.segment(begin, size); };
    for (int i = begin; i < begin + size; ++i) residual[i] = b[i] - row_times(a, x, i);
    rhs_norm2_shares.set(t, b.segment(begin, size).squaredNorm());
    residual_norm2_shares.set(t, own(residual).squaredNorm());
    barrier.wait();
    const double rhs_norm2 = rhs_norm2_shares.sum();
    const double threshold = std::max(tolerance * tolerance * rhs_norm2, std::numeric_limits<double>::min());
    double residual_norm2 = residual_norm2_shares.sum();
    int iterations = 0;
    if (rhs_norm2 == 0.0) {
      own(x).setZero();
      residual_norm2 = 0.0;
    } else if (residual_norm2 >= threshold) {
      m.apply_in_team(residual, p, starts, barrier);  // the first search direction
      rz_shares.set(t, own(residual).dot(own(p)));
      barrier.wait();
      double rz = rz_shares.sum();
      while (iterations < max_iterations) {
        for (int i = begin; i < begin + size; ++i) tmp[i] = row_times(a, p, i);
        pq_shares.set(t, own(p).dot(own(tmp)));
        barrier.wait();
        const double alpha = rz / pq_shares.sum();
        own(x) += alpha * own(p);
        own(residual) -= alpha * own(tmp);
        residual_norm2_shares.set(t, own(residual).squaredNorm());
        barrier.wait();
        residual_norm2 = residual_norm2_shares.sum();
        if (residual_norm2 < threshold) break;
        m.apply_in_team(residual, z, starts, barrier);
        rz_shares.set(t, own(residual).dot(own(z)));
        barrier.wait();
        const double rz_old = rz;
        rz = rz_shares.sum();
        own(p) = own(z) + (rz / rz_old) * own(p);
        barrier.wait();  // the next product reads all of p
        ++iterations;
      }
    }
    if (t == 0) {
      stats.iterations = iterations;
      stats.relative_residual = rhs_norm2 == 0.0 ? 0.0 : std::sqrt(residual_norm2 / rhs_norm2);
      stats.converged = stats.relative_residual <= tolerance;
      if (!stats.converged) stats.failure = kIterationLimitReached;
    }
  }
  return stats;
}

}  // namespace mps
