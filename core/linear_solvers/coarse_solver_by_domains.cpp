#include "linear_solvers/coarse_solver_by_domains.hpp"

#include <omp.h>

#include <Eigen/CholmodSupport>
#include <algorithm>
#include <utility>

namespace mps {

struct CoarseSolverByDomains::Supernodal {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> factor;
};

CoarseSolverByDomains::CoarseSolverByDomains() = default;
CoarseSolverByDomains::~CoarseSolverByDomains() = default;

namespace {
// The slab of each unknown: T slabs of about n / T unknowns each across the axis of the longest
// extent of the points (the cut across it is the shortest).
std::vector<int> slabs(const std::vector<Vec3>& point, int domains) {
  const int n = static_cast<int>(point.size());
  std::vector<int> slab(n, 0);
  if (domains < 2 || n == 0) return slab;
  Vec3 low = point[0], high = point[0];
  for (const Vec3& p : point) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  Eigen::Index axis = 0;
  (high - low).maxCoeff(&axis);
  std::vector<double> key(n);
  for (int c = 0; c < n; ++c) key[c] = point[c][axis];
  std::vector<double> sorted = key;
  std::vector<double> bound(domains - 1);
  for (int t = 1; t < domains; ++t) {
    const auto nth = sorted.begin() + static_cast<long>(n) * t / domains;
    std::nth_element(sorted.begin(), nth, sorted.end());
    bound[t - 1] = *nth;
  }
  for (int c = 0; c < n; ++c) {
    slab[c] = static_cast<int>(std::upper_bound(bound.begin(), bound.end(), key[c]) - bound.begin());
  }
  return slab;
}
}  // namespace

// Fronts whose factorisation (about s^3 flops for a separator of s) CHOLMOD's supernodal LLT does
// faster than the domains' simplicial LDLT: the header's last paragraph.
constexpr double kSupernodalFrontFlops = 3e7;

bool CoarseSolverByDomains::cut(const Eigen::SparseMatrix<double>& a, const std::vector<Vec3>& point, int domains) {
  const int n = static_cast<int>(a.rows());
  std::vector<int> slab = slabs(point, std::max(domains, 2));  // two slabs at least: the fronts' measure
  separator_.clear();
  for (int c = 0; c < n; ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      if (slab[it.row()] < slab[c]) {
        separator_.push_back(c);
        break;
      }
    }
  }
  const double s = static_cast<double>(separator_.size());
  if (s * s * s > kSupernodalFrontFlops) return false;
  // One domain where asked for, or where the dense separator system would outweigh the sparse work.
  if (domains < 2 || s * s * s > 4.0 * static_cast<double>(n) * static_cast<double>(n)) {
    separator_.clear();
    std::fill(slab.begin(), slab.end(), 0);
    domains = 1;
  }
  domains = std::max(1, domains);
  if (domain_count() != domains) domains_ = std::vector<Domain>(domains);  // built in place: a factor cannot move
  for (Domain& domain : domains_) domain.order.clear();
  std::vector<char> in_separator(n, 0);
  for (const int c : separator_) in_separator[c] = 1;
  for (int c = 0; c < n; ++c) {
    if (!in_separator[c]) domains_[slab[c]].order.push_back(c);
  }
  for (Domain& domain : domains_) domain.size = static_cast<int>(domain.order.size());
  return true;
}

namespace {
// The upper triangle of A(order, order) in the new numbering local[order[k]] = k (local[c] < 0: c
// left out), rows sorted in each column: what SimplicialLDLT<Upper> reads without a copy, and
// AMD through selfadjointView. Written straight into the result's arrays, sized once for all the
// entries of the chosen columns: it runs for every domain at every step, where growing vectors
// and copying them took longer than the entries' own work.
Eigen::SparseMatrix<double> upper_submatrix(const Eigen::SparseMatrix<double>& a, const std::vector<int>& order,
                                            int size, const std::vector<int>& local) {
  const int* outer = a.outerIndexPtr();
  long room = 0;
  for (int k = 0; k < size; ++k) room += outer[order[k] + 1] - outer[order[k]];
  Eigen::SparseMatrix<double> b(size, size);
  b.resizeNonZeros(room);
  int* inner = b.innerIndexPtr();
  double* values = b.valuePtr();
  int kept = 0;
  b.outerIndexPtr()[0] = 0;
  for (int k = 0; k < size; ++k) {
    const int first = kept;
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, order[k]); it; ++it) {
      const int row = local[it.row()];
      if (row < 0 || row > k) continue;
      int at = kept++;  // insertion into the column's sorted rows (a coarse column is short)
      for (; at > first && inner[at - 1] > row; --at) {
        inner[at] = inner[at - 1];
        values[at] = values[at - 1];
      }
      inner[at] = row;
      values[at] = it.value();
    }
    b.outerIndexPtr()[k + 1] = kept;
  }
  b.resizeNonZeros(kept);
  return b;
}
}  // namespace

// local: -1 for every unknown on entry and on return (the caller's scratch, one per thread).
bool CoarseSolverByDomains::factorize_domain(const Eigen::SparseMatrix<double>& a, Domain& domain,
                                             std::vector<int>& local) const {
  const int size = domain.size, s = separator_size(), m = size + s;
  // D_t in AMD order (of A_tt; of A itself when the domain is all of it), from the upper triangle:
  // on a general matrix Eigen's AMD first forms the pattern of A + A^T (a transpose and a sum).
  if (size > 0) {
    for (int k = 0; k < size; ++k) local[domain.order[k]] = k;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    if (size == a.rows()) {
      Eigen::AMDOrdering<int>()(a.selfadjointView<Eigen::Upper>(), inverse);
    } else {
      Eigen::AMDOrdering<int>()(upper_submatrix(a, domain.order, size, local).selfadjointView<Eigen::Upper>(), inverse);
    }
    const std::vector<int> members = domain.order;
    for (int k = 0; k < size; ++k) domain.order[k] = members[inverse.indices()[k]];
  }
  domain.order.resize(size);
  domain.order.insert(domain.order.end(), separator_.begin(), separator_.end());
  for (int k = 0; k < m; ++k) local[domain.order[k]] = k;
  const Eigen::SparseMatrix<double> b = upper_submatrix(a, domain.order, m, local);
  domain.factor.analyzePattern(b);
  domain.factor.factorize(b);  // reads b's upper triangle in place (compute() would copy it)
  for (const int c : domain.order) local[c] = -1;
  // A positive definite B_t has positive pivots only (SimplicialLDLT itself stops at a zero one).
  if (domain.factor.info() != Eigen::Success || !(domain.factor.vectorD().array() > 0.0).all()) return false;
  // L_SS: the last s columns of L, a dense lower triangle.
  const Eigen::SparseMatrix<double>& l = domain.factor.matrixL().nestedExpression();
  domain.separator_factor = Eigen::MatrixXd::Identity(s, s);
  for (int j = size; j < m; ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(l, j); it; ++it) {
      domain.separator_factor(it.row() - size, j - size) = it.value();
    }
  }
  domain.inverse_pivot = domain.factor.vectorD().head(size).cwiseInverse();
  domain.work.resize(m);
  domain.separator_sum.resize(s);
  return true;
}

bool CoarseSolverByDomains::factorize(const Eigen::SparseMatrix<double>& a, const std::vector<Vec3>& point,
                                      int domains) {
  if (!cut(a, point, domains)) return factorize_supernodal(a);
  supernodal_.reset();
  const int count = domain_count();
  bool positive = true;
#pragma omp parallel num_threads(count) reduction(&& : positive)
  {
    std::vector<int> local(static_cast<std::size_t>(a.rows()), -1);
    for (int d = omp_get_thread_num(); d < count; d += omp_get_num_threads()) {
      positive = factorize_domain(a, domains_[d], local) && positive;
    }
  }
  const int s = separator_size();
  if (!positive || s == 0) return positive;
  // S = A_SS - sum_t L_St D_t L_St^T.
  std::vector<int> position(static_cast<std::size_t>(a.rows()), -1);
  for (int i = 0; i < s; ++i) position[separator_[i]] = i;
  Eigen::MatrixXd schur = Eigen::MatrixXd::Zero(s, s);
  for (int i = 0; i < s; ++i) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, separator_[i]); it; ++it) {
      if (position[it.row()] >= 0) schur(position[it.row()], i) = it.value();
    }
  }
  // Domain t's factor ends with L_SS D_SS L_SS^T = A_SS - L_St D_t L_St^T (the Schur complement of
  // B_t's domain block): S = sum_t (A_SS - L_St D_t L_St^T) - (T - 1) A_SS.
  schur *= 1.0 - count;
  for (const Domain& domain : domains_) {
    const Eigen::VectorXd pivot = domain.factor.vectorD().tail(s);
    schur.noalias() += domain.separator_factor * pivot.asDiagonal() * domain.separator_factor.transpose();
  }
  schur_.compute(schur);
  return schur_.info() == Eigen::Success;
}

// All of A_c by CHOLMOD, which orders it (a factor analysed anew: the pattern changes every step).
bool CoarseSolverByDomains::factorize_supernodal(const Eigen::SparseMatrix<double>& a) {
  domains_.clear();
  separator_.clear();
  if (!supernodal_) {
    supernodal_ = std::make_unique<Supernodal>();
    supernodal_->factor.cholmod().print = 0;  // a failure is the preconditioner's to report
  }
  supernodal_->factor.compute(a);
  return supernodal_->factor.info() == Eigen::Success;  // not positive definite: a failed LLT
}

void CoarseSolverByDomains::solve_in_team(const std::vector<std::vector<double>>& shares, Eigen::VectorXd& x,
                                          TeamBarrier& barrier) const {
  const int threads = omp_get_num_threads(), t = omp_get_thread_num(), count = domain_count();
  const auto b = [&](int c) {
    double sum = shares[0][c];
    for (int u = 1; u < threads; ++u) sum += shares[u][c];
    return sum;
  };
  if (supernodal_) {  // on the first thread; x is whole at the caller's next barrier
    if (t != 0) return;
    Eigen::VectorXd sum(x.size());
    for (long c = 0; c < sum.size(); ++c) sum[c] = b(static_cast<int>(c));
    x = supernodal_->factor.solve(sum);
    return;
  }
  for (int d = t; d < count; d += threads) {  // u_t = L_t^-1 b_t, and L_St u_t
    const Domain& domain = domains_[d];
    for (int k = 0; k < domain.size; ++k) domain.work[k] = b(domain.order[k]);
    domain.work.tail(separator_size()).setZero();
    domain.factor.matrixL().solveInPlace(domain.work);  // its separator part is v = -L_SS^-1 L_St u_t
    domain.separator_sum.noalias() =
        domain.separator_factor.triangularView<Eigen::Lower>() * domain.work.tail(separator_size());
  }
  barrier.wait();
  // x_S = S^-1 (b_S - sum_t L_St u_t), on each thread that needs it: the same operations give the
  // same numbers on each, and there is no barrier to wait at before the domains go on.
  Eigen::VectorXd separator_solution(separator_size());
  if (separator_size() > 0 && t < count) {
    for (int i = 0; i < separator_size(); ++i) separator_solution[i] = b(separator_[i]);
    for (const Domain& domain : domains_) separator_solution += domain.separator_sum;  // - L_St u_t
    separator_solution = schur_.solve(separator_solution);
    if (t == 0) {
      for (int i = 0; i < separator_size(); ++i) x[separator_[i]] = separator_solution[i];
    }
  }
  for (int d = t; d < count; d += threads) {  // x_t = L_t^-T (D_t^-1 u_t - L_St^T x_S)
    const Domain& domain = domains_[d];
    // [D_t^-1 u_t; L_SS^T x_S] through L^-T: the separator part becomes x_S, the domain's x_t.
    domain.work.head(domain.size) = domain.work.head(domain.size).cwiseProduct(domain.inverse_pivot);
    domain.work.tail(separator_size()).noalias() =
        domain.separator_factor.triangularView<Eigen::Lower>().transpose() * separator_solution;
    domain.factor.matrixU().solveInPlace(domain.work);
    for (int k = 0; k < domain.size; ++k) x[domain.order[k]] = domain.work[k];
  }
}

}  // namespace mps
