// Wall particles' pressure for the pressure gradient. By default ("solved": no object) a wall particle
// keeps the value of its own Poisson row (or eos); those rows lack the dummies' share, and above the
// free surface the value is 0, so the wall is not the fluid's field continued: at the still tank's
// corners a gradient exact for linear fields (standard_corrected) then pulls the fluid into the corner
// and the tank blows up within 0.5 s (commit 974be2a's message). Extrapolating the fluid's pressure
// to the wall (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057, eq. 27, wall at rest) makes walls
// and fluid one field.
#pragma once
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

class WallPressure {
 public:
  virtual ~WallPressure() = default;
  // Rewrites the pressure of the wall particles from the fluid's pressure at the step's positions.
  virtual void apply(Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                     const OperatorScale& scale, double density, const Vec3& gravity) const = 0;
  // Whether the pressure Poisson equation's wall rows are this continuation too (PoissonPressure).
  virtual bool continues_into_poisson() const { return false; }
};

// p_w = sum_f w_wf (p_f + rho g . (r_w - r_f)) / sum_f w_wf over the fluid neighbours within the
// gradient's radius: the hydrostatic continuation of the fluid's pressure into the wall. It is not
// clipped at zero: above the free surface it continues the field below zero, so that the wall
// particles there do not read as a kink in it (clipped, a surface particle at a side wall is pushed
// into the fluid). A wall particle without fluid neighbours reads 0.
//
// in_poisson = false ("hydrostatic"): only the gradient reads it; the Poisson equation keeps the walls'
// own rows, flat inside the wall (no dummy share), so the fluid's pressure that it solves for is not the
// one whose continuation the gradient then sees: in the still tank the floor-corner particles drift into
// the corner at a steady 7 mm/s from the first step (standard_corrected, divergence, gamma 0; commit
// 86dea4d's message). in_poisson = true ("hydrostatic_poisson"): the Poisson equation's wall rows are
// the same continuation, so that the hydrostatic field is its solution on the still lattice
// (poisson_pressure.hpp).
class WallPressureHydrostatic final : public WallPressure {
 public:
  explicit WallPressureHydrostatic(bool in_poisson = false) : in_poisson_(in_poisson) {}
  void apply(Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel, const OperatorScale& scale,
             double density, const Vec3& gravity) const override;
  bool continues_into_poisson() const override { return in_poisson_; }

 private:
  bool in_poisson_;
  mutable std::vector<double> extrapolated_;
  // The loop's thread shares, moved toward balance run by run (particle_shares.hpp).
  mutable ParticleShares shares_;
};

}  // namespace mps
