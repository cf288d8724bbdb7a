// Eq. 29, weakly compressible MPS (Shakibaeinia & Jin 2010): the Tait equation of state
// P_i = (rho0 c0^2/gamma)[(n*_i/n0)^gamma - 1], gamma = 7, from the number density at r*.
// No linear system: the pressure is explicit, so dt is bound by the sound speed
// (dt <= C l0/c0, EQUATIONS.md D). P = 0 on the free surface (n* < beta n0, eq. 31) and P >= 0.
#pragma once
#include "pressure_formulation.hpp"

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
