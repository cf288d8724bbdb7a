// How a formulation turns the predicted state into pressure. The step asks it
// where the pressure lives (at r* for the PND and EOS forms, at r^n for the
// divergence forms: review Figure 2) and lets it compute p; no step loop copies.
#pragma once
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "stepping/phase_timer.hpp"

namespace mps {

struct PressureContext {
  Particles& particles;                   // pressure is written here; number_density and free_surface are set
  const NeighbourSearch& neighbours;      // at the positions the formulation asked for
  const Kernel& kernel;
  const ReferenceScales& scales;
  const std::vector<double>& lambda;      // per particle (eqs. 15 or 30)
  const std::vector<Vec3>& velocity;      // u*, the predicted velocity
  double dt = 0.0;
  double density = 0.0;
  PhaseTimer& timer;
  Vec3 gravity = Vec3::Zero();        // the step's (ramped) g
  // WallPressure::continues_into_poisson: the walls' Poisson rows continue the fluid's field.
  bool walls_continue_fluid = false;
};

// Of the linear solve, where the formulation has one (SolveStats, linear_solver.hpp).
struct PressureStats {
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = true;
  const char* failure = "";
};

class PressureFormulation {
 public:
  virtual ~PressureFormulation() = default;
  // true: move particles to r* = r^n + dt u* and search again before the pressure.
  virtual bool evaluates_at_predicted_positions() const = 0;
  virtual PressureStats compute(PressureContext& context) = 0;
  // c0 of an explicit (equation-of-state) pressure, whose acoustic bound limits dt; 0: none.
  virtual double sound_speed() const { return 0.0; }
  // Whether the case's linear solver takes part (summary.json lists it as a model only then).
  virtual bool solves_linear_system() const { return false; }
};

}  // namespace mps
