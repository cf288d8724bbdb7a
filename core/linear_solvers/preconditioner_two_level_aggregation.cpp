#include "linear_solvers/preconditioner_two_level_aggregation.hpp"

#include <omp.h>

#include <algorithm>
#include <optional>
#include <utility>

namespace mps {

namespace {
// sum of values[k] z[index[k]] over k in [begin, end), in four partial sums: one running sum
// waits for each add (4 cycles), which made a 3D row of 125 terms 3x slower than Eigen's product.
// Inlined: a call per row part (four in the backward sweep) cost a third of a cycle's time.
[[gnu::always_inline]] inline double partial_row_product(const double* values, const int* index, const double* z, int begin, int end) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int k = begin;
  for (; k + 4 <= end; k += 4) {
    s0 += values[k] * z[index[k]];
    s1 += values[k + 1] * z[index[k + 1]];
    s2 += values[k + 2] * z[index[k + 2]];
    s3 += values[k + 3] * z[index[k + 3]];
  }
  for (; k < end; ++k) s0 += values[k] * z[index[k]];
  return (s0 + s1) + (s2 + s3);
}

// The first entry in [begin, end) of a row whose column is at least `column` (columns sorted): in
// most rows every column lies in the thread's own block, and the first test answers.
[[gnu::always_inline]] inline int first_at_or_after(const int* index, int begin, int end, int column) {
  if (begin == end || index[begin] >= column) return begin;
  if (index[end - 1] < column) return end;
  return static_cast<int>(std::lower_bound(index + begin, index + end, column) - index);
}

// [first, last) of n items for thread t of T: contiguous, in thread order.
std::pair<int, int> thread_share(int n, int t, int threads) {
  return {static_cast<int>(static_cast<long>(n) * t / threads), static_cast<int>(static_cast<long>(n) * (t + 1) / threads)};
}
}  // namespace

void TwoLevelAggregationPreconditioner::setup(int rows, const int* outer, const int* inner, const double* values) {
  eigen_assert(static_cast<int>(aggregation_.of_row.size()) == rows);
  rows_ = rows;
  outer_ = outer;
  inner_ = inner;
  values_ = values;
  if (!find_diagonal()) {  // not SPD: Gauss-Seidel has no pivot
    info_ = Eigen::NumericalIssue;
    return;
  }
  build_coarse_matrix();
  const bool positive = coarse_solver_.factorize(coarse_, aggregation_.point, omp_get_max_threads());
  info_ = positive ? Eigen::Success : Eigen::NumericalIssue;
  coarse_correction_.resize(aggregation_.count);
}

// a_ii > 0 in every row, and where it sits.
bool TwoLevelAggregationPreconditioner::find_diagonal() {
  diagonal_.assign(rows_, -1);
  inverse_diagonal_.resize(rows_);
  bool positive = true;
#pragma omp parallel for schedule(static) reduction(&& : positive)
  for (int i = 0; i < rows_; ++i) {
    for (int k = outer_[i]; k < outer_[i + 1]; ++k) {
      if (inner_[k] == i) diagonal_[i] = k;
    }
    if (diagonal_[i] < 0 || values_[diagonal_[i]] <= 0.0) {
      positive = false;
    } else {
      inverse_diagonal_[i] = 1.0 / values_[diagonal_[i]];
    }
  }
  return positive;
}

// The rows of each aggregate, in increasing order (a counting sort).
TwoLevelAggregationPreconditioner::Members TwoLevelAggregationPreconditioner::list_members() const {
  const std::vector<int>& of_row = aggregation_.of_row;
  const int count = aggregation_.count;
  Members members{std::vector<int>(count + 1, 0), std::vector<int>(rows_)};
  for (int i = 0; i < rows_; ++i) ++members.start[of_row[i] + 1];
  for (int c = 0; c < count; ++c) members.start[c + 1] += members.start[c];
  std::vector<int> fill(members.start.begin(), members.start.end() - 1);
  for (int i = 0; i < rows_; ++i) members.rows[fill[of_row[i]]++] = i;
  return members;
}

// A_c(I, J) = sum of a_ij over i in aggregate I, j in aggregate J (= R A R^T), one coarse row at a
// time: a marker per coarse column finds the entry a term adds to. O(nnz(A)), no triplet sort. Each
// thread builds a contiguous range of coarse rows in its own arrays, copied into place once the row
// lengths are summed; a row does not depend on the thread that builds it.
void TwoLevelAggregationPreconditioner::build_coarse_matrix() {
  const std::vector<int>& of_row = aggregation_.of_row;
  const int count = aggregation_.count;
  const Members members = list_members();
  std::vector<int> outer(count + 1, 0);
  coarse_.resize(count, count);
#pragma omp parallel
  {
    const auto [first, last] = thread_share(count, omp_get_thread_num(), omp_get_num_threads());
    std::vector<int> inner;
    std::vector<double> values;
    std::vector<int> entry_of(count, -1);  // where column J sits in the row being built
    std::vector<std::pair<int, double>> row;
    for (int c = first; c < last; ++c) {
      row.clear();
      for (int m = members.start[c]; m < members.start[c + 1]; ++m) {
        const int i = members.rows[m];
        for (int k = outer_[i]; k < outer_[i + 1]; ++k) {
          const int column = of_row[inner_[k]];
          if (entry_of[column] < 0) {
            entry_of[column] = static_cast<int>(row.size());
            row.emplace_back(column, 0.0);
          }
          row[entry_of[column]].second += values_[k];
        }
      }
      for (const auto& e : row) entry_of[e.first] = -1;
      std::sort(row.begin(), row.end());
      for (const auto& e : row) {
        inner.push_back(e.first);
        values.push_back(e.second);
      }
      outer[c + 1] = static_cast<int>(row.size());
    }
#pragma omp barrier
#pragma omp single
    {
      for (int c = 0; c < count; ++c) outer[c + 1] += outer[c];
      // Row-major arrays of a symmetric matrix are its column-major arrays.
      coarse_.resizeNonZeros(outer[count]);
      std::copy(outer.begin(), outer.end(), coarse_.outerIndexPtr());
    }
    std::copy(inner.begin(), inner.end(), coarse_.innerIndexPtr() + outer[first]);
    std::copy(values.begin(), values.end(), coarse_.valuePtr() + outer[first]);
  }
}

// The first rows of the T threads' blocks, and rows_: contiguous blocks of about nnz(A) / T
// entries each (the sweeps' work).
std::vector<int> TwoLevelAggregationPreconditioner::block_starts(int threads) const {
  std::vector<int> starts(threads + 1, rows_);
  for (int t = 0; t < threads; ++t) {
    const long entry = static_cast<long>(outer_[rows_]) * t / threads;
    starts[t] = static_cast<int>(std::lower_bound(outer_, outer_ + rows_, entry) - outer_);
  }
  return starts;
}

void TwoLevelAggregationPreconditioner::prepare_team(int threads) const {
  if (static_cast<int>(coarse_shares_.size()) < threads) coarse_shares_.resize(threads);
  for (std::vector<double>& share : coarse_shares_) share.resize(aggregation_.count);
  if (threads > 1) before_sweep_.resize(rows_);  // read across blocks only
}

void TwoLevelAggregationPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  prepare_team(omp_get_max_threads());  // a parallel region's team is at most that
  std::optional<TeamBarrier> barrier;
#pragma omp parallel
  {
#pragma omp single
    barrier.emplace(omp_get_num_threads());
    apply_in_team(r, z, block_starts(omp_get_num_threads()), *barrier);
  }
}

void TwoLevelAggregationPreconditioner::apply_in_team(const Eigen::VectorXd& r, Eigen::VectorXd& z,
                                                      const std::vector<int>& starts, TeamBarrier& barrier) const {
  const std::vector<int>& of_row = aggregation_.of_row;
  double* x = z.data();
  const double* before = before_sweep_.data();
  const int threads = omp_get_num_threads(), t = omp_get_thread_num();
  const int begin = starts[t], end = starts[t + 1];
  eigen_assert(threads <= static_cast<int>(coarse_shares_.size()));
  // Forward sweep from z = 0: z_i = (r_i - sum_{begin<=j<i} a_ij z_j) / a_ii (columns sorted: j < i
  // first); the other blocks' z_j are still 0. On T threads the block's z is zeroed first, by
  // stores that do not wait on one another: where the host puts the two CPUs on separate caches the
  // sweep, a chain of dependent rows, stalled on getting its lines of z to write to, and the pressure
  // solve on two threads took 5 % longer (commit dcbc45e's message). The copy that the other
  // blocks read is made after the sweep, out of the chain (measured only together with the zeroing).
  if (threads > 1) std::fill(x + begin, x + end, 0.0);
  for (int i = begin; i < end; ++i) {
    const int own = first_at_or_after(inner_, outer_[i], diagonal_[i], begin);
    x[i] = (r[i] - partial_row_product(values_, inner_, x, own, diagonal_[i])) * inverse_diagonal_[i];
  }
  if (threads > 1) std::copy(x + begin, x + end, before_sweep_.data() + begin);
  barrier.wait();
  // After that sweep row i's residual is -sum a_ij z_j over the j it left out (j > i, and j in an
  // earlier block); restricted (R r) by each thread over its rows in increasing order, the threads'
  // shares added in thread order.
  std::vector<double>& share = coarse_shares_[t];
  std::fill(share.begin(), share.end(), 0.0);
  for (int i = begin; i < end; ++i) {
    const int own = first_at_or_after(inner_, outer_[i], diagonal_[i], begin);
    share[of_row[i]] -= partial_row_product(values_, inner_, x, outer_[i], own) +
                        partial_row_product(values_, inner_, x, diagonal_[i] + 1, outer_[i + 1]);
  }
  barrier.wait();
  coarse_solver_.solve_in_team(coarse_shares_, coarse_correction_, barrier);
  barrier.wait();
  const double* correction = coarse_correction_.data();
  for (int i = begin; i < end; ++i) x[i] += correction[of_row[i]];
  // Backward sweep: the transpose of the forward one, which keeps the cycle symmetric; the other
  // blocks' z_j at their values before it (forward sweep and coarse correction).
  const auto other_blocks = [&](int first, int last) {
    double s = 0.0;
    for (int k = first; k < last; ++k) s += values_[k] * (before[inner_[k]] + correction[of_row[inner_[k]]]);
    return s;
  };
  for (int i = end - 1; i >= begin; --i) {
    double off_diagonal;
    if (inner_[outer_[i]] >= begin && inner_[outer_[i + 1] - 1] < end) {  // all of row i in the block
      off_diagonal = partial_row_product(values_, inner_, x, outer_[i], diagonal_[i]) +
                     partial_row_product(values_, inner_, x, diagonal_[i] + 1, outer_[i + 1]);
    } else {
      const int own_first = first_at_or_after(inner_, outer_[i], diagonal_[i], begin);
      const int own_last = first_at_or_after(inner_, diagonal_[i] + 1, outer_[i + 1], end);
      off_diagonal =
          (other_blocks(outer_[i], own_first) + partial_row_product(values_, inner_, x, own_first, diagonal_[i])) +
          (partial_row_product(values_, inner_, x, diagonal_[i] + 1, own_last) + other_blocks(own_last, outer_[i + 1]));
    }
    x[i] = (r[i] - off_diagonal) * inverse_diagonal_[i];
  }
}

}  // namespace mps
