// One MPS run: the particles, the chosen models and the semi-implicit step
// (predictor-corrector, review eqs. 32-33, EQUATIONS.md section B). The mps
// command and the VTK source both drive this class, so a case gives the same
// numbers through either.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/case_spec.hpp"
#include "model/cell_order.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"
#include "probes/probes.hpp"
#include "stepping/catalogue.hpp"
#include "stepping/phase_timer.hpp"

namespace mps {

struct RunStatistics {
  long steps = 0;
  // Of the last step: max |u| dt / l0 over the fluid's velocities after the collision step and at
  // the step's end.
  double courant = 0.0;
  double max_courant = 0.0;
  long solver_iterations_total = 0;
  int solver_iterations_max = 0;
  int solver_iterations_last = 0;
  long particles_lost = 0;   // left the domain box
  // Adaptive steps (time.adaptive): the time reached and the step that got there; with a fixed
  // dt, time is steps x dt and these stay 0.
  double time = 0.0;
  double dt = 0.0;
  double max_speed = 0.0;  // of the fluid in the last step (its Courant number's)
  // Pressure solves that missed their tolerance (solver.linear_solver.on_unconverged = "warn" lets the
  // run go on past them), the largest relative residual among them and the step it ended.
  long unconverged_solves = 0;
  double worst_unconverged_residual = 0.0;
  long worst_unconverged_step = 0;
  // Steps whose collision passes ran out with pairs still closing in (PairCollision::kMaxPasses),
  // and the first of them.
  long unsettled_collision_steps = 0;
  long first_unsettled_collision_step = 0;
  double mean_solver_iterations() const {
    return steps > 0 ? static_cast<double>(solver_iterations_total) / static_cast<double>(steps) : 0.0;
  }
};

// Everything of a run that the next step reads, for checkpoints (core/io/checkpoint.hpp): a run
// restored from it repeats the uninterrupted run bit for bit (same build, same thread count).
// The rest (lambda, the pressure matrix, scratch) is rebuilt by every step, and the neighbours' Verlet
// list by the first step after restore() (the pairs do not depend on when it was built); the
// pressure is kept because it is the warm start of the next solve.
struct SimulationState {
  Particles particles;
  RunStatistics statistics;
  std::map<std::string, double> phase_seconds;  // so that summary.json counts the whole run
  // Per catalogue category, the fields its model carries from step to step (carried_fields.hpp).
  std::map<std::string, std::vector<std::vector<double>>> model_fields;
};

class Simulation {
 public:
  // Builds the particles from the case's boxes; a case with mesh shapes
  // (geometry.solids, geometry.fluid_meshes) needs geometry/'s build_scene and
  // the constructor below, and is refused here with an InputError.
  explicit Simulation(const CaseSpec& spec);
  // Runs the given particles (e.g. mps::geometry::build_scene(spec)).
  Simulation(const CaseSpec& spec, Particles particles);

  const CaseSpec& spec() const { return spec_; }
  const Particles& particles() const { return particles_; }
  const ReferenceScales& scales() const { return scales_; }
  const ProbeSet& probes() const { return probes_; }
  const RunStatistics& statistics() const { return stats_; }
  // A step whose Courant number is above this stops the run (blow_up_courant_limit).
  int courant_limit() const { return courant_limit_; }
  const PhaseTimer& timer() const { return timer_; }
  // The case's dt against the Courant, viscous and acoustic bounds, one line per violation
  // (time_step_limits.hpp), found when the run was built.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // What a run that went on past solves that missed their tolerance (on_unconverged = "warn") says at
  // its end; "" when there were none.
  std::string unconverged_solves_warning() const;
  // What a run whose collision step gave up with pairs still closing in says at the end ("" if none).
  std::string unsettled_collisions_warning() const;
  // The models this case runs, by catalogue category, and the step time spent in each
  // (PhaseTimer keys model_time_key(category)); the kernel's is the number density's.
  std::vector<std::pair<std::string, std::string>> active_models() const;
  static std::string model_time_key(const std::string& category) { return "model:" + category; }
  // With a fixed dt, time is step count x dt, so output times are met without drift; adaptive
  // steps add up their dt and land on each output time exactly (advance_to).
  double time() const {
    return spec_.time.adaptive ? stats_.time : static_cast<double>(stats_.steps) * spec_.time.dt;
  }
  long steps() const { return stats_.steps; }
  // Neighbour searches (Verlet lists built) and requests for the pairs, since this object was built.
  long neighbour_searches() const { return neighbours_.searches(); }
  long neighbour_requests() const { return neighbours_.builds(); }
  const NeighbourSearch& neighbours() const { return neighbours_; }
  Vec3 domain_min() const { return domain_min_; }
  Vec3 domain_max() const { return domain_max_; }

  // Throws SimulationFailure naming the step, the time and the cause: a Courant number above 2, a
  // diverged pressure solve, one that missed its tolerance (unless on_unconverged = "warn"; counted
  // in statistics() either way), or NaN/Inf in a named field (position, velocity, pressure) after the
  // phase where it first appears; the particles are then those of the failed step. With time.adaptive
  // the step is next_dt() long, or dt when given (advance_to shortens it to meet an output time).
  void step(double dt = 0.0);
  // The next adaptive step: the case's Courant number at the speed the step may reach, within
  // max_dt and the viscous and acoustic bounds (time_step_limits.hpp).
  double next_dt() const;
  // Steps until time() reaches t; after_step runs after every step. steps_to_reach is for a fixed dt.
  void advance_to(double t, const std::function<void()>& after_step = {});
  // The times of the frames, each the time() of the state there: with time.adaptive 0,
  // output_interval, 2 output_interval, ... up to and including the end time; with a fixed dt each
  // of those rounded up to a whole step (steps_to_reach(t) dt), as advance_to(t) stops there.
  std::vector<double> output_times() const;
  long steps_to_reach(double t) const;

  // A copy of the state (simulation_state.cpp); restore() takes one of the same case, built the
  // same way (particle count and dimension are checked: InputError otherwise).
  SimulationState state() const;
  void restore(const SimulationState& state);

 private:
  // Whether the step about to start reorders the particles by cell (solver.reorder_interval), and
  // the reordering (simulation_reorder.cpp).
  bool reorders_now() const;
  void reorder_by_cell();
  void compute_number_density();
  void predict_velocity(double dt, PairSource pairs);
  // g at the step's start: the case's gravity, ramped in over physics.gravity_ramp_time (gravity_ramp.hpp).
  Vec3 gravity() const;
  void mark_lost_particles();
  double fastest_fluid_speed() const;
  template <typename Value>
  void check_finite(const char* field, const std::vector<Value>& values, const char* phase) const;
  [[noreturn]] void fail(const std::string& cause) const;
  // Counts a solve that missed its tolerance and stops the run unless on_unconverged = "warn".
  void note_unconverged_solve(const PressureStats& solve);
  void note_unsettled_collision();

  CaseSpec spec_;
  Particles particles_;
  SolverModels models_;
  ReferenceScales scales_;
  ProbeSet probes_;
  int courant_limit_;  // blow_up_courant_limit (time_step_limits.hpp)
  NeighbourSearch neighbours_;
  PhaseTimer timer_;
  RunStatistics stats_;
  Vec3 domain_min_, domain_max_;
  CellGrid reorder_grid_;  // of the neighbour search's radius over its domain box
  // Scratch of one step, written before they are read in every step: a reordering, which comes
  // first in a step, leaves them alone.
  std::vector<Vec3> start_position_;  // r^n while the formulation works at r*
  std::vector<Vec3> work_;            // viscous Laplacian, then pressure acceleration
  std::vector<double> lambda_;
  ParticleShares number_density_shares_;
  std::vector<std::string> warnings_;
};

}  // namespace mps
