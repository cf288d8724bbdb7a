// Eq. 29, weakly compressible MPS (Shakibaeinia & Jin 2010): the Tait equation of state
// P_i = (rho0 c0^2/gamma)[(n*_i/n0)^gamma - 1], gamma = 7, from the number density at r*.
// No linear system: the pressure is explicit, so dt is bound by the sound speed
// (dt <= C l0/c0, EQUATIONS.md D). P = 0 on the free surface (n* < beta n0, eq. 31) and P >= 0.
// The pressure does work on the particles and nothing dissipates it, so the gradient matters:
// measured in the still tank (l0 = 0.02 m, c0 = 25 m/s ~ 10 sqrt(gH), dt = 0.2 ms), the
// minimum-pressure forms (eqs. 16, 18) are not antisymmetric and the kinetic energy keeps
// growing (80 J/m at t = 2 s with eq. 16, kernel 3; 106 J/m with eq. 18, kernel 6 at 3.1 l0);
// with eq. 17 (p_i + p_j) or eq. 19 it saturates (11 J/m eq. 17, 14 J/m eq. 19, kernel 3; 2 J/m eq. 17,
// kernel 6 at 3.1 l0). That noise is not the start-up wave: it reaches the same level with gravity at
// once or ramped in over 0.5 s (physics.gravity_ramp_time; there it grows from t ~ 0.2 s, when the
// loading has barely begun), and at dt 0.1 ms. A viscosity of the
// size of an artificial one (Monaghan 2005: nu = alpha h c0/(2(d+2)); 5e-3 m2/s is alpha ~ 0.05) damps
// it (0.02-0.05 J/m at t = 2 s, kernel 6); the ramp then takes the floor pressure's scatter from
// 10.6 % to 0.5 %. What stays is a smooth offset of the floor (wall-particle) reading,
// 0.86 rho g H + rho c0^2 1.6e-3 over c0 = 18-30 m/s: the wall reads below the fluid above it, and the
// settled packing's number-density excess over n0 (~0.16 %) reads as rho c0^2 times it. Both are
// independent of dt; they cancel near c0 = 22 m/s (integration.hydrostatic_2d_pressure_eos, c0 = 20).
#pragma once
#include "pressure/pressure_formulation.hpp"

namespace mps {

class PressureEos final : public PressureFormulation {
 public:
  static constexpr double kTaitExponent = 7.0;  // eq. 29, water
  explicit PressureEos(double sound_speed) : sound_speed_(sound_speed) {}
  bool evaluates_at_predicted_positions() const override { return true; }
  PressureStats compute(PressureContext& context) override;
  double sound_speed() const override { return sound_speed_; }

 private:
  double sound_speed_;  // c0 [m/s]
};

}  // namespace mps
