// Pressure-gradient models (review eqs. 12, 16-19): each writes -<grad P>_i / rho
// for the fluid particles. Dummy and lost particles take no part; wall
// particles contribute their pressure, which keeps the wall impermeable.
#pragma once
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

class PressureGradient {
 public:
  virtual ~PressureGradient() = default;
  virtual void accelerate(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                          const OperatorScale& scale, double density, std::vector<Vec3>& acceleration) const = 0;
};

// The pair-sum family: -(d/(n0 rho)) sum_j f(P_i, P_j, Pmin_i, Pmin_j) r_ij w_ij / r^2,
// where Pmin_i is the least pressure over i and its neighbours (eq. 16). Each form (Form, which
// derives from PairwisePressureGradient<Form>) states f as pair_pressure(), called directly in the
// pair loop (inlined, not through the vtable), and may hide the flags below.
template <typename Form>
class PairwisePressureGradient : public PressureGradient {
 public:
  void accelerate(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                  const OperatorScale& scale, double density, std::vector<Vec3>& acceleration) const final;

  // f reads Pmin (eq. 16): the least pressure is found first.
  static constexpr bool kUsesMinimum = true;
  // Eq. 18 adds the repulsion of the pair (i, m), m the neighbour of least pressure.
  static constexpr bool kAddsMinimumPartnerTerm = false;
  // The corrected forms multiply the sum by the inverse of the moment matrix
  // M_i = (d/n0) sum_j w_ij r_ij r_ij^T / r^2 (Randles & Libersky 1996; Khayyer & Gotoh 2011, "GC"):
  // M_i = I on a full lattice, so nothing changes there, and the gradient of a linear field is exact
  // where the neighbourhood is cut (the free surface, corners), which eq. 12 alone is not.
  static constexpr bool kCorrectsWithMomentMatrix = false;

 private:
  mutable std::vector<double> pmin_;
  mutable std::vector<int> argmin_;
  // The loops' thread shares, moved toward balance run by run (particle_shares.hpp).
  mutable ParticleShares shares_, minimum_shares_;
};

// Eq. 12: f = P_j - P_i (exact for linear fields, attractive where p falls).
class GradientStandard final : public PairwisePressureGradient<GradientStandard> {
 public:
  static constexpr bool kUsesMinimum = false;
  static double pair_pressure(double p_i, double p_j, double, double) { return p_j - p_i; }
};

// Eq. 12 with the moment matrix: exact for linear fields at any neighbourhood. At the free surface
// eq. 12 alone gives M_i grad p, half of dp/dy on the surface row (2.1 l0, kernel 3).
class GradientStandardCorrected final : public PairwisePressureGradient<GradientStandardCorrected> {
 public:
  static constexpr bool kUsesMinimum = false;
  static constexpr bool kCorrectsWithMomentMatrix = true;
  static double pair_pressure(double p_i, double p_j, double, double) { return p_j - p_i; }
};

// Eq. 16, Koshizuka et al. (1998): f = P_j - Pmin_i, purely repulsive, so particles do not cluster.
class GradientPmin final : public PairwisePressureGradient<GradientPmin> {
 public:
  static double pair_pressure(double, double p_j, double pmin_i, double) { return p_j - pmin_i; }
};

// Eq. 17, Lee et al. (2011), also EMPS: f = P_j + P_i. Every pair repels when P >= 0 (the step
// clips negative pressure); exact on linear fields of a full lattice, where sum_j r_ij w/r^2 = 0,
// but not zero-order consistent next to a free surface.
class GradientRepulsiveSum final : public PairwisePressureGradient<GradientRepulsiveSum> {
 public:
  static constexpr bool kUsesMinimum = false;
  static double pair_pressure(double p_i, double p_j, double, double) { return p_j + p_i; }
};

// Eq. 19, Khayyer & Gotoh (2008), CMPS: f = (P_i + P_j) - (Pmin_i + Pmin_j), antisymmetric in
// (i, j), so the pair forces cancel and momentum is conserved. It is not a gradient of linear
// fields: on a full lattice P_i - Pmin_i is the same for all particles and the sum vanishes.
class GradientKhayyerGotoh final : public PairwisePressureGradient<GradientKhayyerGotoh> {
 public:
  static double pair_pressure(double p_i, double p_j, double pmin_i, double pmin_j) {
    return (p_i + p_j) - (pmin_i + pmin_j);
  }
};

// Eq. 18, Sanchez-Mondragon (2016), read as in EQUATIONS.md: eq. 16 plus the term of the
// least-pressure neighbour m, (P_i - Pmin_i) r_im w_im / r_im^2, that eq. 16 drops.
// With one density rho the factor 2/(rho_i + rho_j) is 1/rho.
class GradientSanchezMondragon final : public PairwisePressureGradient<GradientSanchezMondragon> {
 public:
  static constexpr bool kAddsMinimumPartnerTerm = true;
  static double pair_pressure(double, double p_j, double pmin_i, double) { return p_j - pmin_i; }
};

extern template class PairwisePressureGradient<GradientStandard>;
extern template class PairwisePressureGradient<GradientStandardCorrected>;
extern template class PairwisePressureGradient<GradientPmin>;
extern template class PairwisePressureGradient<GradientRepulsiveSum>;
extern template class PairwisePressureGradient<GradientKhayyerGotoh>;
extern template class PairwisePressureGradient<GradientSanchezMondragon>;

}  // namespace mps
