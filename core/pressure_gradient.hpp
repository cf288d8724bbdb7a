// Pressure-gradient models (review eqs. 12, 16-19): each writes -<grad P>_i / rho
// for the fluid particles. Dummy and lost particles take no part; wall
// particles contribute their pressure, which keeps the wall impermeable.
#pragma once
#include <vector>

#include "kernel.hpp"
#include "neighbour_search.hpp"
#include "operator_scale.hpp"

namespace mps {

class PressureGradient {
 public:
  virtual ~PressureGradient() = default;
  virtual void accelerate(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                          const OperatorScale& scale, double density, std::vector<Vec3>& acceleration) const = 0;
};

// The pair-sum family: -(d/(n0 rho)) sum_j f(P_i, P_j, Pmin_i, Pmin_j) r_ij w_ij / r^2,
// where Pmin_i is the least pressure over i and its neighbours (eq. 16).
class PairwisePressureGradient : public PressureGradient {
 public:
  void accelerate(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                  const OperatorScale& scale, double density, std::vector<Vec3>& acceleration) const override;

 protected:
  virtual double pair_pressure(double p_i, double p_j, double pmin_i, double pmin_j) const = 0;
  // Eq. 18 adds the repulsion of the pair (i, m), m the neighbour of least pressure.
  virtual bool adds_minimum_partner_term() const { return false; }

 private:
  void local_minimum(const Particles& particles, const NeighbourSearch& neighbours, double re,
                     std::vector<double>& pmin, std::vector<int>& argmin) const;
  mutable std::vector<double> pmin_;
  mutable std::vector<int> argmin_;
};

// Eq. 12: f = P_j - P_i (exact for linear fields, attractive where p falls).
class GradientStandard final : public PairwisePressureGradient {
 protected:
  double pair_pressure(double p_i, double p_j, double, double) const override { return p_j - p_i; }
};

// Eq. 16, Koshizuka et al. (1998): f = P_j - Pmin_i, purely repulsive, so particles do not cluster.
class GradientPmin final : public PairwisePressureGradient {
 protected:
  double pair_pressure(double, double p_j, double pmin_i, double) const override { return p_j - pmin_i; }
};

// Eq. 18, Sanchez-Mondragon (2016), read as in EQUATIONS.md: eq. 16 plus the term of the
// least-pressure neighbour m, (P_i - Pmin_i) r_im w_im / r_im^2, that eq. 16 drops.
// With one density rho the factor 2/(rho_i + rho_j) is 1/rho.
class GradientSanchezMondragon final : public PairwisePressureGradient {
 protected:
  double pair_pressure(double, double p_j, double pmin_i, double) const override { return p_j - pmin_i; }
  bool adds_minimum_partner_term() const override { return true; }
};

}  // namespace mps
