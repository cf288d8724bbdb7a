// The exact solve of the two-level preconditioner's coarse system A_c x = b, shared by the threads
// of a team: one level of nested dissection (George 1973). The unknowns are cut into T slabs of
// equal count across the longest extent of their points; an unknown coupled to one of an earlier
// slab goes to the separator S, the others of slab t form domain D_t, so that no two domains couple:
//   A_c = [A_11 .. 0 A_1S; 0 .. A_TT A_TS; A_S1 .. A_ST A_SS].
// Domain t's thread factorises B_t = A_c[D_t + S, D_t + S], a principal submatrix (so positive
// definite), with Eigen's SimplicialLDLT, D_t in AMD order and S last: B_t = L D L^T with
// L = [L_t 0; L_St L_SS], so that L_t D_t L_t^T = A_tt and L_St D_t L_t^T = A_St. Then
//   S   = A_SS - sum_t A_St A_tt^-1 A_tS = A_SS - sum_t L_St D_t L_St^T   (dense, Eigen's LLT),
// and a solve is the block elimination with the domains first:
//   u_t = L_t^-1 b_t;   x_S = S^-1 (b_S - sum_t L_St u_t);   x_t = L_t^-T (D_t^-1 u_t - L_St^T x_S),
// with one barrier, after the u_t (each thread solves the small separator system itself).
// The result is that of one factorisation of A_c (to rounding), but the orderings, factorisations
// and triangular solves of the domains run at the same time, each on 1/T of the unknowns. On one
// thread there is one domain and no separator: Eigen's LDLT of A_c in AMD order.
// The separator's dense Schur complement is factorised on one thread, in s^3/3 flops, while a sparse
// factorisation of a 3D grid's n unknowns takes of order n^2 flops (2D: n^1.5): a cut with s^3 > 4 n^2
// (more slabs than two through a 3D block) falls back to one domain, factorised on thread 0. In 2D
// the separator is a column of cells across the fluid; a cut in two across a 3D box's longest extent
// has s <= n^(2/3) and keeps its domains: on this 2-core machine two domains factorise 1.6-2.4x and
// solve 1.5-2.5x faster than one on 3D blocks of 864 to 27,000 unknowns (build/bin/coarse_domains,
// docs/performance.md, "Tools").
// Large fronts go to CHOLMOD (issue 28: 3D at a million particles, where the coarse factorisation
// had become a third of the run). A separator that halves the system has s unknowns (the cut above
// for two slabs), and a sparse factorisation spends about s^3 flops on the dense fronts it leaves
// (3D: s ~ n^(2/3), so n^2; 2D: s ~ n^(1/2)). Where s^3 > 3e7 the coarse system is factorised whole
// by SuiteSparse CHOLMOD's supernodal LLT (its own fill-reducing ordering, METIS where AMD fills too
// much, and dense blocks for the fronts) and solved on the team's first thread, on any team size: at
// a million 3D particles it halved the solve (docs/performance.md, "3D at scale"); near s^3 = 1.7e7
// the two took as long, and the 2D coarse systems (s of 50-100) keep the domains, where Eigen's
// factorisation is the faster.
#pragma once
#include <memory>
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <vector>

#include "model/particles.hpp"
#include "parallel/team_barrier.hpp"

namespace mps {

class CoarseSolverByDomains {
 public:
  // Cuts the unknowns (point[c]: where unknown c lies) into `domains` slabs and factorises, the
  // domains in a parallel region of their own. A: symmetric, both triangles stored. False where A
  // is not positive definite (a pivot that is not positive).
  bool factorize(const Eigen::SparseMatrix<double>& a, const std::vector<Vec3>& point, int domains);
  // x = A^-1 b, b the sum of `shares` (one vector per thread of the team), by every thread of the
  // enclosing team (any size: domain d goes to thread d mod T), which waits at `barrier`; x is whole
  // when all threads return, or, factorised whole (supernodal), after the team's next barrier.
  void solve_in_team(const std::vector<std::vector<double>>& shares, Eigen::VectorXd& x, TeamBarrier& barrier) const;
  int separator_size() const { return static_cast<int>(separator_.size()); }
  int domain_count() const { return static_cast<int>(domains_.size()); }
  // Whether the last factorize() took the whole system to CHOLMOD (the header's last paragraph).
  bool supernodal() const { return supernodal_ != nullptr; }

  CoarseSolverByDomains();
  ~CoarseSolverByDomains();

 private:
  using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>;
  struct Domain {
    std::vector<int> order;  // the unknowns in elimination order: D_t (AMD), then S
    int size = 0;            // |D_t|
    Factor factor;
    Eigen::MatrixXd separator_factor;                              // L_SS (unit lower)
    Eigen::VectorXd inverse_pivot;                                 // D_t^-1
    mutable Eigen::VectorXd work;                                  // u_t, then x_t, in factor order
    mutable Eigen::VectorXd separator_sum;                         // L_St u_t
  };
  struct Supernodal;  // CHOLMOD's factor of all of A_c
  // False where the fronts are large: the system goes to CHOLMOD whole.
  bool cut(const Eigen::SparseMatrix<double>& a, const std::vector<Vec3>& point, int domains);
  bool factorize_supernodal(const Eigen::SparseMatrix<double>& a);
  bool factorize_domain(const Eigen::SparseMatrix<double>& a, Domain& domain, std::vector<int>& local) const;

  std::vector<Domain> domains_;
  std::vector<int> separator_;  // S, increasing
  Eigen::LLT<Eigen::MatrixXd> schur_;
  std::unique_ptr<Supernodal> supernodal_;  // set while the system is factorised whole
};

}  // namespace mps
