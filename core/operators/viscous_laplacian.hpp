// Laplacian models of the velocity for the viscous term nu <lap u> (review eqs. 14, 20, 21).
// Wall and dummy particles take part with their velocity (zero for fixed walls): the
// no-slip condition. The Poisson matrix always uses eq. 14 (poisson_pressure.hpp).
#pragma once
#include <utility>
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

// Where an operator takes its pairs: the rows of the last build(), or the Verlet list at the
// particles' positions, with no rows built there (NeighbourSearch::for_each_pair_within).
enum class PairSource { rows, verlet_list };

class ViscousLaplacian {
 public:
  virtual ~ViscousLaplacian() = default;
  // Called once before the first apply, with the initial lattice's spacing.
  virtual void calibrate(const Kernel& kernel, double re, double l0, int dimension) = 0;
  // laplacian_i = <lap u>_i for the fluid particles, zero elsewhere. The same pairs from either
  // source; the sums run in another order (rows: by class of radius, then index; the Verlet list: by
  // index), so the results agree to round-off.
  virtual void apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                     const OperatorScale& scale, PairSource source, std::vector<Vec3>& laplacian) const = 0;
};

// The pair-sum family: <lap u>_i = factor sum_j g(r_ij) (u_j - u_i), each model saying its g.
class PairSumLaplacian : public ViscousLaplacian {
 public:
  double factor() const { return factor_; }

 protected:
  // The sum with g of the pairs from `source`: row_weights(i, k) of pair k of particle i's row, or,
  // from the Verlet list, list_weights(r, count, g) of the distances r of particle i's pairs.
  template <typename RowWeights, typename ListWeights>
  void sum_pairs(const Particles& particles, const NeighbourSearch& neighbours, const OperatorScale& scale,
                 PairSource source, RowWeights row_weights, ListWeights list_weights,
                 std::vector<Vec3>& laplacian) const;
  double factor_ = 0.0;
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  mutable ParticleShares shares_;
  // Per thread: a particle's Verlet-list pairs, their indices and their r (then their g).
  mutable std::vector<std::pair<std::vector<int>, std::vector<double>>> scratch_;
};

// Eq. 14, Koshizuka & Oka (1996): (2d/(lambda n0)) sum_j (u_j - u_i) w_ij, exact for
// quadratic fields on the lattice when lambda is the lattice sum (its own normalisation).
class LaplacianStandard final : public PairSumLaplacian {
 public:
  void calibrate(const Kernel& kernel, double re, double l0, int dimension) override;
  // g = w: the neighbour list's stored weights, read in the loop (no call per pair).
  void apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
             const OperatorScale& scale, PairSource source, std::vector<Vec3>& laplacian) const override;
};

// Laplacians whose raw lattice value of lap(x^2) is far from the exact 2 (EQUATIONS.md tables
// of eqs. 20-21). They are calibrated on the initial lattice: a scale factor, computed once in
// calibrate(), makes lap(x^2) exactly 2 at a lattice point, as lambda does for eq. 14.
class LatticeCalibratedLaplacian : public PairSumLaplacian {
 public:
  void calibrate(const Kernel& kernel, double re, double l0, int dimension) final;
  void apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
             const OperatorScale& scale, PairSource source, std::vector<Vec3>& laplacian) const final;
  // g(r) of the paper's sum (without its constant prefactor).
  virtual double pair_weight(const Kernel& kernel, double r, double re, int dimension) const = 0;
  // The paper's uncalibrated lap(x^2) on the lattice (the EQUATIONS.md tables); 2 is exact.
  double raw_lattice_value() const { return raw_lattice_value_; }

 protected:
  // The paper's constant in front of (1/n0) sum_j g (u_j - u_i).
  virtual double prefactor(int dimension) const = 0;

 private:
  double raw_lattice_value_ = 0.0;
};

// Eq. 20, Khayyer & Gotoh (2010) higher-order Laplacian, original form (EQUATIONS.md):
// (1/n0) sum_j div(phi_ij grad w_ij), g = w'' - w'/r in 2D and g = w'' in 3D (Khayyer &
// Gotoh 2012), i.e. g = w'' + (d - 3) w'/r; for kernel 3 this is 3 re/r^3 (2D), 2 re/r^3 (3D).
class LaplacianKhayyerGotoh final : public LatticeCalibratedLaplacian {
 public:
  double pair_weight(const Kernel& kernel, double r, double re, int dimension) const override;

 protected:
  double prefactor(int) const override { return 1.0; }
};

// Eq. 21, Xu & Jin (2016), consistent reading (EQUATIONS.md): (d/n0) sum_j (phi_ij/r^2)
// [(d + 2) w + r w'], the factor d + 2 being what quadratic consistency needs in 3D too.
class LaplacianXuJin final : public LatticeCalibratedLaplacian {
 public:
  double pair_weight(const Kernel& kernel, double r, double re, int dimension) const override;

 protected:
  double prefactor(int dimension) const override { return dimension; }
};

}  // namespace mps
