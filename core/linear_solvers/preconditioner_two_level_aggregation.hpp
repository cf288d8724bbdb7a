// Two-level aggregation preconditioner for conjugate gradient on the pressure matrix, a plain
// (unsmoothed) aggregation method (Vanek, Mandel & Brezina 1996; Notay 2010). One application is
// the symmetric cycle
//   z  = forward Gauss-Seidel sweep on A z = r from z = 0,
//   z += R^T A_c^-1 R (r - A z)      with the Galerkin coarse matrix A_c = R A R^T,
//   z  = backward Gauss-Seidel sweep on A z = r,
// where R sums the unknowns of each aggregate (piecewise-constant prolongation R^T). Gauss-Seidel
// damps the error that varies from particle to particle, the coarse solve the smooth error that
// Jacobi-preconditioned CG needs O(1/l0) iterations to carry across the fluid: with aggregates of
// a fixed number of particles the iteration count stays flat as l0 shrinks. The backward sweep is
// the transpose of the forward one and the coarse solve is exact, so the preconditioner is
// symmetric positive definite, as CG requires. A_c is factorised by Eigen's SimplicialLDLT (AMD):
// on the dam break's coarse systems (581, 2275, 8994 unknowns at l0 0.012, 0.006, 0.003) it took
// 0.4, 2.3, 28 ms against 6.7, 20, 82 ms for CHOLMOD's supernodal LLT. On T threads it is
// factorised and solved by T domains and a separator (coarse_solver_by_domains.hpp), each thread
// its own domain.
//
// On T OpenMP threads the sweeps are hybrid Gauss-Seidel (block Gauss-Seidel / block Jacobi, as in
// hypre's and Trilinos' threaded smoothers): thread t sweeps its own contiguous block of rows (about
// nnz(A)/T entries), taking the unknowns of other blocks at their values from before the sweep.
// That is Gauss-Seidel with M = blockdiag(D + L) (forward) and its transpose (backward), so the
// cycle stays symmetric; it is positive definite because M + M^T - A = D - (the couplings between
// blocks) is diagonally dominant (a_ii is at least the sum of |a_ij| over all of row i's couplings,
// of which those to other blocks are a part), strictly in every row that couples in its own block. Only the few rows that couple to
// another block lose their Gauss-Seidel update, so the iteration count stays that of one thread. On
// one thread the block is every row: the sweeps, and every result, are those of plain Gauss-Seidel
// (a multicolour ordering would make the result independent of T, but change it on one thread too);
// on T threads the preconditioner, and so the last bits of the solution (about 1e-11 of the dam
// break's pressures), depend on T. The coarse solve is exact on any T (to rounding). Before the
// domains, thread 0 factorised A_c and solved with it while the others waited; with two domains the
// pressure solve of the 2D dam break at l0 0.006 (about 2,300 coarse unknowns, a separator of one column)
// went from 9.7 to 8.5 ms a step on two threads of this 2-core machine (solver_benchmark.py --no-3d
// --l0 0.006, its "solve [ms/step]", on 3a3fd42 against bb36b99).
//
// Used as Eigen's preconditioner type: set_aggregates(), then ConjugateGradient::compute(A) calls
// compute(A), which keeps a view of A (A must outlive the solve) and factorises A_c. The catalogue's
// solver runs it in conjugate_gradient_team (one parallel region per solve) through apply_in_team.
#pragma once
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <vector>

#include "linear_solvers/cell_aggregation.hpp"
#include "linear_solvers/coarse_solver_by_domains.hpp"
#include "parallel/team_barrier.hpp"

namespace mps {

class TwoLevelAggregationPreconditioner {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  void set_aggregates(Aggregation aggregation) { aggregation_ = std::move(aggregation); }

  // A: symmetric, compressed sparse (row- or column-major: the same arrays for a symmetric matrix).
  template <typename MatrixType>
  TwoLevelAggregationPreconditioner& compute(const MatrixType& a) {
    eigen_assert(a.isCompressed() && a.rows() == a.cols());
    setup(static_cast<int>(a.rows()), a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr());
    return *this;
  }
  template <typename MatrixType>
  TwoLevelAggregationPreconditioner& analyzePattern(const MatrixType&) {
    return *this;
  }
  template <typename MatrixType>
  TwoLevelAggregationPreconditioner& factorize(const MatrixType& a) {
    return compute(a);
  }

  // z = M^-1 r, evaluated into z (CG's z = precond.solve(r) allocates nothing).
  template <typename Rhs>
  Eigen::Solve<TwoLevelAggregationPreconditioner, Rhs> solve(const Eigen::MatrixBase<Rhs>& r) const {
    return Eigen::Solve<TwoLevelAggregationPreconditioner, Rhs>(*this, r.derived());
  }
  template <typename Rhs>
  void _solve_impl(const Rhs& r, Eigen::VectorXd& z) const {
    apply(r, z);
  }
  Eigen::ComputationInfo info() const { return info_; }
  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return rows_; }
  int coarse_size() const { return aggregation_.count; }

  // The first rows of the blocks of T threads, and rows(): contiguous, about nnz(A) / T entries each.
  std::vector<int> block_starts(int threads) const;
  // z = M^-1 r by the threads of the enclosing OpenMP parallel region, all of which call it; thread
  // t sweeps rows [starts[t], starts[t + 1]) (starts = block_starts(team size)) and reads r there only;
  // the team waits at `barrier`. prepare_team(T) first, outside the region, for a team of at most T threads.
  void prepare_team(int threads) const;
  void apply_in_team(const Eigen::VectorXd& r, Eigen::VectorXd& z, const std::vector<int>& starts,
                     TeamBarrier& barrier) const;

 private:
  void setup(int rows, const int* outer, const int* inner, const double* values);
  bool find_diagonal();
  struct Members {
    std::vector<int> start;  // the rows of aggregate c: rows[start[c] .. start[c + 1]), increasing
    std::vector<int> rows;
  };
  Members list_members() const;
  void build_coarse_matrix();
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

  Aggregation aggregation_;
  int rows_ = 0;
  const int* outer_ = nullptr;  // A's arrays, not a copy
  const int* inner_ = nullptr;
  const double* values_ = nullptr;
  std::vector<int> diagonal_;  // index of a_ii in row i (columns sorted, as Eigen keeps them)
  Eigen::VectorXd inverse_diagonal_;
  Eigen::SparseMatrix<double> coarse_;
  CoarseSolverByDomains coarse_solver_;
  Eigen::ComputationInfo info_ = Eigen::Success;
  mutable std::vector<std::vector<double>> coarse_shares_;  // each thread's part of R r
  mutable Eigen::VectorXd coarse_correction_;
  mutable Eigen::VectorXd before_sweep_;  // z after the forward sweep, read across blocks
};

}  // namespace mps
