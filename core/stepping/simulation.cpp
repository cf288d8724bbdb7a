#include "stepping/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "kernels/reference_values.hpp"
#include "model/errors.hpp"
#include "parallel/loop_schedule.hpp"
#include "scene/scene_builder.hpp"
#include "stepping/gravity_ramp.hpp"
#include "stepping/time_step_limits.hpp"

namespace mps {

namespace {

// The Verlet list's skin in l0: searched anew when a particle has moved half of it. On the 2D dam
// break (case.json, to 0.3 s, Courant up to 0.23 a step) 0.6 to 1.0 l0 took the least time in
// the neighbour code (a search about every 2.5 steps at 0.6, every 4 at 1.0); at 0.4 and less it
// searched so often that it took longer than a search at every build (issue 27). 0.6 keeps the
// list smallest.
constexpr double kVerletSkin = 0.6;

OperatorScale scale_for(const Kernel& kernel, double re_over_l0, double l0, int dimension) {
  const LatticeSums sums = lattice_sums(kernel, re_over_l0 * l0, l0, dimension);
  return OperatorScale{re_over_l0 * l0, sums.n0, sums.lambda};
}

Particles particles_of_boxes(const CaseSpec& spec) {
  if (!spec.mesh_solids.empty() || !spec.mesh_fluids.empty()) {
    const auto& shape = spec.mesh_solids.empty() ? spec.mesh_fluids[0].shape : spec.mesh_solids[0].shape;
    throw InputError(shape.where + ": mesh shapes are built by the geometry layer (mps::geometry::build_scene), "
                     "which this front end does not use");
  }
  return build_particles(spec);
}

}  // namespace

Simulation::Simulation(const CaseSpec& spec) : Simulation(spec, particles_of_boxes(spec)) {}

Simulation::Simulation(const CaseSpec& spec, Particles particles)
    : spec_(spec),
      particles_(std::move(particles)),
      models_(make_models(spec.solver, spec.l0, spec.dimension)),
      probes_(spec.probes, particles_, std::sqrt(spec.dimension) * spec.l0),
      courant_limit_(blow_up_courant_limit(spec)) {
  particles_.shrink_to_fit();  // the scene builders add particles one at a time
  particles_.number_in_scene_order();
  use_default_loop_schedule();
  const int d = spec_.dimension;
  const double l0 = spec_.l0;
  const auto& radii = spec_.solver.radii;
  scales_.number_density = scale_for(*models_.kernel, radii.number_density, l0, d);
  scales_.gradient = scale_for(*models_.kernel, radii.gradient, l0, d);
  scales_.laplacian = scale_for(*models_.kernel, radii.laplacian, l0, d);
  models_.laplacian->calibrate(*models_.kernel, scales_.laplacian.re, l0, d);
  const double re_max = l0 * std::max({radii.number_density, radii.gradient, radii.laplacian});

  if (particles_.count(ParticleType::fluid) == 0) {
    throw InputError(spec_.name + ": geometry.fluid_boxes: no fluid particle lies inside the fluid boxes");
  }
  check_fluid_inside_tanks(spec_, particles_, spec_.name);
  if (spec_.has_domain) {
    domain_min_ = spec_.domain_min;
    domain_max_ = spec_.domain_max;
  } else {
    // The particles' box with room for splashes: a band of re around it and the
    // height of the scene again above it.
    domain_min_ = domain_max_ = particles_.position[0];
    for (const auto& x : particles_.position) {
      domain_min_ = domain_min_.cwiseMin(x);
      domain_max_ = domain_max_.cwiseMax(x);
    }
    const int up = d - 1;
    const double height = domain_max_[up] - domain_min_[up];
    for (int a = 0; a < d; ++a) {
      domain_min_[a] -= 2.0 * re_max;
      domain_max_[a] += 2.0 * re_max;
    }
    domain_max_[up] += height;
  }
  // The pairs of a step's searches (at r^n and r*) and of the next steps come from one Verlet list
  // reaching kVerletSkin l0 beyond re_max (neighbour_search.hpp).
  neighbours_.configure(domain_min_, domain_max_, re_max, d, kVerletSkin * l0);
  // The reordering's cells are of side l0, by x, then y, then z, the vertical fastest: the order in
  // which the scene builder lists the lattice (so the first reordering leaves a lattice scene as it
  // is), restored as the flow mixes it. Other orders measured slower, on the 3D dam break (l0 0.0145 m,
  // 303,843 particles, two-level CG, 1 thread, 5 steps) against the scene's: the pressure solve took
  // 1.47x its time with cells of the search radius in rows along x (its Gauss-Seidel sweeps run
  // through the rows in order, and the rows of one cell depend on one another), 1.47x with cells of
  // side l0 in Morton order; on the 2D dam break (case.json, paper-divergence, to 0.3 s) rows of l0
  // along x took 1.05x the time of columns.
  // The cells' faces at whole multiples of l0, halfway between lattice points ((i + 1/2) l0), so that a
  // particle moving a little about its point stays in its cell.
  const Vec3 lattice_corner = (domain_min_ / l0).array().floor().matrix() * l0;
  reorder_grid_ = cell_grid(lattice_corner, domain_max_, l0, d);
  // Every operator reads w at one of these radii: the search stores it once per pair.
  neighbours_.use_radii(*models_.kernel, {scales_.number_density.re, scales_.gradient.re, scales_.laplacian.re});
  for (const auto& x : particles_.position) {
    if (!neighbours_.contains(x)) {
      throw InputError(spec_.name + ": geometry.domain: particles of the geometry lie outside the domain box");
    }
  }
  // In cell order from the start when the run reorders (step 0 then needs no search of its own).
  if (spec_.solver.reorder_interval > 0) reorder_by_cell();
  // The initial state's number density and surface, so that frame 0 shows them.
  neighbours_.build(particles_.position, particles_.type);
  compute_number_density();
  models_.free_surface->flag(particles_, neighbours_, scales_.number_density);
  warnings_ = time_step_warnings(spec_, particles_, scales_.laplacian, models_.pressure->sound_speed());
}

std::vector<std::pair<std::string, std::string>> Simulation::active_models() const {
  const SolverSpec& s = spec_.solver;
  const bool solves = models_.pressure->solves_linear_system();
  std::vector<std::pair<std::string, std::string>> models;
  for (const auto& category : catalogue()) {
    if (category.name != "linear_solver") {
      models.emplace_back(category.name, category.chosen(s));
    } else if (solves) {  // the linear solver, with its preconditioner, only where a system is solved
      models.emplace_back(category.name, category.chosen(s) + " (" + s.linear_solver.preconditioner + ")");
    }
  }
  if (solves) models.emplace_back("poisson_moment", s.poisson_moment);
  return models;
}

long Simulation::steps_to_reach(double t) const {
  // A thousandth of a step of tolerance: t = k interval must not need one step more.
  return static_cast<long>(std::ceil(t / spec_.time.dt - 1e-3));
}

std::vector<double> Simulation::output_times() const {
  std::vector<double> nominal;
  const double interval = spec_.time.output_interval;
  const long count = static_cast<long>(std::floor(spec_.time.end / interval + 1e-9));
  for (long k = 0; k <= count; ++k) nominal.push_back(static_cast<double>(k) * interval);
  if (spec_.time.end - nominal.back() > 1e-9 * interval) nominal.push_back(spec_.time.end);
  if (spec_.time.adaptive) return nominal;  // advance_to lands on each
  // With a fixed dt the state reaches t at steps_to_reach(t) steps, at time() = steps x dt: that is the
  // frame's time (an interval below dt would give one state twice: it is written once).
  std::vector<double> times;
  for (const double t : nominal) {
    const double reached = static_cast<double>(steps_to_reach(t)) * spec_.time.dt;
    if (times.empty() || reached > times.back()) times.push_back(reached);
  }
  return times;
}

double Simulation::next_dt() const {
  const TimeSpec& time = spec_.time;
  // The speed at the end of the step: the fastest particle now plus what gravity adds over the
  // longest step, so that the step's Courant number stays under the target while the flow speeds up.
  const double speed = stats_.max_speed + spec_.physics.gravity.norm() * time.max_dt;
  double dt = std::min(time.max_dt, courant_time_step(time.courant, spec_.l0, speed));
  const double nu = spec_.physics.viscosity;
  if (nu > 0.0) dt = std::min(dt, scales_.laplacian.lambda / (2.0 * spec_.dimension * nu));
  const double c0 = models_.pressure->sound_speed();
  if (c0 > 0.0) dt = std::min(dt, kAcousticCourantWarning * spec_.l0 / c0);
  return dt;
}

void Simulation::advance_to(double t, const std::function<void()>& after_step) {
  if (spec_.time.adaptive) {
    // Stop at t exactly: the step that would cross it is shortened, and one that would leave
    // less than a thousandth of a step before it is stretched to it.
    while (t - stats_.time > 1e-9 * std::max(1.0, t)) {
      const double dt = next_dt();
      const bool lands = stats_.time + dt * (1.0 + 1e-3) >= t;
      step(lands ? t - stats_.time : dt);
      if (lands) stats_.time = t;
      if (after_step) after_step();
    }
    return;
  }
  const long target = steps_to_reach(t);
  while (stats_.steps < target) {
    step();
    if (after_step) after_step();
  }
}

void Simulation::compute_number_density() {
  const long n = static_cast<long>(particles_.size());
  const double re = scales_.number_density.re;
  const PairWeights weight = neighbours_.weights(*models_.kernel, re);
  for_each_particle(number_density_shares_, n, [&](long i) {
    double sum = 0.0;
    for (std::size_t k = neighbours_.begin(i); k < neighbours_.end(i, re); ++k) {
      if (particles_.type[neighbours_.neighbour(k)] == ParticleType::lost) continue;
      sum += weight(particles_.position, i, k);
    }
    particles_.number_density[i] = sum;
  });
}

// Eq. 32, first half, with eq. 34's turbulent stress: u* = u^n + dt (nu <lap u>^n + g + (1/rho) div tau),
// g taken at the step's start while physics.gravity_ramp_time lasts (gravity_ramp.hpp).
void Simulation::predict_velocity(double dt, PairSource pairs) {
  {
    PhaseTimer::Scope scope(timer_, "model:laplacian");
    models_.laplacian->apply(particles_, neighbours_, *models_.kernel, scales_.laplacian, pairs, work_);
  }
  const double nu = spec_.physics.viscosity;
  const Vec3 g = gravity();
  const long n = static_cast<long>(particles_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) work_[i] = nu * work_[i] + g;
  if (models_.turbulence) {
    PhaseTimer::Scope scope(timer_, "model:turbulence");
    models_.turbulence->add_acceleration(particles_, neighbours_, *models_.kernel, scales_, dt, work_);
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (particles_.is_fluid(i)) particles_.velocity[i] += dt * work_[i];
  }
}

Vec3 Simulation::gravity() const {
  return gravity_ramp_factor(time(), spec_.physics.gravity_ramp_time) * spec_.physics.gravity;
}

void Simulation::mark_lost_particles() {
  const long n = static_cast<long>(particles_.size());
  long lost = 0;
#pragma omp parallel for schedule(static) reduction(+ : lost)
  for (long i = 0; i < n; ++i) {
    if (particles_.is_fluid(i) && !neighbours_.contains(particles_.position[i])) {
      particles_.type[i] = ParticleType::lost;
      particles_.velocity[i].setZero();
      particles_.pressure[i] = 0.0;
      ++lost;
    }
  }
  stats_.particles_lost += lost;
}

namespace {

bool is_finite_value(const Vec3& v) { return v.allFinite(); }
bool is_finite_value(double v) { return std::isfinite(v); }

}  // namespace

// A failure within the step in progress: its number and the time it started from.
void Simulation::fail(const std::string& cause) const {
  std::ostringstream why;
  why << cause << " at step " << stats_.steps + 1 << " (t = " << time() << " s)";
  throw SimulationFailure(why.str());
}

void Simulation::note_unconverged_solve(const PressureStats& solve) {
  ++stats_.unconverged_solves;
  if (stats_.unconverged_solves == 1 || solve.relative_residual > stats_.worst_unconverged_residual) {
    stats_.worst_unconverged_residual = solve.relative_residual;
    stats_.worst_unconverged_step = stats_.steps + 1;
  }
  if (spec_.solver.linear_solver.on_unconverged == "warn") return;
  std::ostringstream why;
  why << "pressure solve did not converge at step " << stats_.steps + 1 << " (t = " << time()
      << " s): relative residual " << solve.relative_residual << " after " << solve.iterations
      << " iterations: " << solve.failure
      << "; solver.linear_solver.on_unconverged = \"warn\" goes on regardless";
  throw SimulationFailure(why.str());
}

void Simulation::note_unsettled_collision() {
  if (stats_.unsettled_collision_steps++ == 0) stats_.first_unsettled_collision_step = stats_.steps + 1;
}

std::string Simulation::unsettled_collisions_warning() const {
  if (stats_.unsettled_collision_steps == 0) return "";
  std::ostringstream text;
  text << stats_.unsettled_collision_steps << " collision step" << (stats_.unsettled_collision_steps == 1 ? "" : "s")
       << " (the first at step " << stats_.first_unsettled_collision_step
       << ") ended their passes with pairs still closing in within solver.collision_distance";
  return text.str();
}

std::string Simulation::unconverged_solves_warning() const {
  if (stats_.unconverged_solves == 0 || spec_.solver.linear_solver.on_unconverged != "warn") return "";
  std::ostringstream text;
  text << stats_.unconverged_solves << " pressure solve" << (stats_.unconverged_solves == 1 ? "" : "s")
       << " did not converge and the run went on (solver.linear_solver.on_unconverged = \"warn\"); the worst, at "
       << "step " << stats_.worst_unconverged_step << ", ended with a relative residual of "
       << stats_.worst_unconverged_residual << ": the results are not those of the solved pressure";
  return text.str();
}

// Checked after each phase that writes the field, so that the cause is the field and the phase where
// the NaN first appears (a NaN velocity would otherwise move its particle off the search grid, and it
// would be counted as lost, or reach the pressure solve and be reported as its divergence).
template <typename Value>
void Simulation::check_finite(const char* field, const std::vector<Value>& values, const char* phase) const {
  const long n = static_cast<long>(values.size());
  long first = n;  // the lowest-numbered particle with a value that is not finite, on any thread count
#pragma omp parallel for schedule(static) reduction(min : first)
  for (long i = 0; i < n; ++i) {
    if (!is_finite_value(values[i])) first = std::min(first, i);
  }
  if (first == n) return;
  std::ostringstream why;
  // Named by its index in the scene as built, as the frames number it (the particles may be reordered).
  why << "NaN or Inf in field '" << field << "' of particle " << particles_.id[first] << " after " << phase;
  fail(why.str());
}

void Simulation::step(double step_dt) {
  const double dt = spec_.time.adaptive ? (step_dt > 0.0 ? step_dt : next_dt()) : spec_.time.dt;
  const double rho = spec_.physics.density;
  const long n = static_cast<long>(particles_.size());
  const bool at_predicted = models_.pressure->evaluates_at_predicted_positions();
  // The pairs at r^n: rows where the pressure is taken there or a turbulence model reads them; a
  // step whose pressure is at r* reads them only for the viscous term, once, from the Verlet list
  // (issue 27: one build a step less).
  const PairSource pairs_at_start = at_predicted && !models_.turbulence ? PairSource::verlet_list : PairSource::rows;
  {
    PhaseTimer::Scope scope(timer_, "neighbours");
    if (reorders_now()) reorder_by_cell();
    if (pairs_at_start == PairSource::rows) {
      neighbours_.build(particles_.position, particles_.type);
    } else {
      neighbours_.update_verlet_list(particles_.position, particles_.type);
    }
  }
  {
    PhaseTimer::Scope scope(timer_, "explicit_terms");
    predict_velocity(dt, pairs_at_start);
  }
  check_finite("velocity", particles_.velocity, "the explicit terms");
  if (at_predicted) {
    // r* = r^n + dt u* (EQUATIONS.md B, PND-based step 4), its pairs taken after the collision step's
    // moves below.
    start_position_ = particles_.position;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (particles_.is_fluid(i)) particles_.position[i] += dt * particles_.velocity[i];
    }
    mark_lost_particles();
  }
  double collision_speed = 0.0;
  if (models_.collision) {
    if (at_predicted) {  // the collision reads the Verlet list, which must hold at r*
      PhaseTimer::Scope scope(timer_, "neighbours");
      neighbours_.update_verlet_list(particles_.position, particles_.type);
    }
    PhaseTimer::Scope scope(timer_, "collision");
    PhaseTimer::Scope model_scope(timer_, "model:collision");
    if (!models_.collision->apply(particles_, neighbours_, dt, at_predicted)) note_unsettled_collision();
    check_finite("velocity", particles_.velocity, "the collision step");
    check_finite("position", particles_.position, "the collision step");
    // At r* the particles stood where this speed took them; at r^n it is the u* the pressure reads.
    collision_speed = fastest_fluid_speed();
  }
  if (at_predicted) {
    // The pairs at r*, after the collision's moves: from the Verlet list of the step's start unless
    // the move took a particle half the skin from it.
    PhaseTimer::Scope scope(timer_, "neighbours");
    neighbours_.build(particles_.position, particles_.type);
  }
  PressureStats pressure_stats;
  {
    PhaseTimer::Scope scope(timer_, "pressure_assembly");
    {
      PhaseTimer::Scope model_scope(timer_, "model:kernel");
      compute_number_density();
    }
    {
      PhaseTimer::Scope model_scope(timer_, "model:free_surface");
      models_.free_surface->flag(particles_, neighbours_, scales_.number_density);
    }
    PhaseTimer::Scope model_scope(timer_, "model:lambda");
    models_.lambda->compute(particles_, neighbours_, *models_.kernel, scales_.laplacian, dt, particles_.velocity,
                            lambda_);
  }
  PressureContext context{particles_, neighbours_, *models_.kernel, scales_, lambda_, particles_.velocity,
                          dt,         rho,         timer_, gravity(),
                          models_.wall_pressure && models_.wall_pressure->continues_into_poisson()};
  {
    // The linear solver's share is the pressure_solve phase; run_summary takes it out of this one.
    PhaseTimer::Scope model_scope(timer_, "model:pressure");
    try {
      pressure_stats = models_.pressure->compute(context);
    } catch (const SimulationFailure& diverged) {
      fail(diverged.what());
    }
  }
  if (!pressure_stats.converged) note_unconverged_solve(pressure_stats);
  check_finite("pressure", particles_.pressure, "the pressure computation");
  if (models_.wall_pressure) {
    PhaseTimer::Scope model_scope(timer_, "model:wall_pressure");
    models_.wall_pressure->apply(particles_, neighbours_, *models_.kernel, scales_.gradient, rho, gravity());
  }
  {
    PhaseTimer::Scope scope(timer_, "correction");
    {
      PhaseTimer::Scope model_scope(timer_, "model:gradient");
      models_.gradient->accelerate(particles_, neighbours_, *models_.kernel, scales_.gradient, rho, work_);
    }
    // Eq. 32 second half and eq. 33: u^{n+1} = u* - (dt/rho) grad p; r^{n+1} = r^n + dt u^{n+1}.
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (!particles_.is_fluid(i)) continue;
      particles_.velocity[i] += dt * work_[i];
      const Vec3& base = at_predicted ? start_position_[i] : particles_.position[i];
      particles_.position[i] = base + dt * particles_.velocity[i];
    }
    check_finite("velocity", particles_.velocity, "the pressure correction");
    check_finite("position", particles_.position, "the pressure correction");
    if (models_.collision) {  // the models that test the wall where the step ends (collision_model.hpp)
      PhaseTimer::Scope model_scope(timer_, "model:collision");
      models_.collision->after_correction(particles_, neighbours_, dt);
    }
    // The step's Courant number: its fastest velocity, the collision step's or the end's (with the
    // end-of-step collision), before the particles that left the domain are stopped.
    stats_.courant = std::max(collision_speed, fastest_fluid_speed()) * dt / spec_.l0;
    mark_lost_particles();
  }
  ++stats_.steps;
  stats_.max_speed = stats_.courant * spec_.l0 / dt;
  if (spec_.time.adaptive) {
    stats_.time += dt;
    stats_.dt = dt;
  }
  stats_.max_courant = std::max(stats_.max_courant, stats_.courant);
  stats_.solver_iterations_last = pressure_stats.iterations;
  stats_.solver_iterations_total += pressure_stats.iterations;
  stats_.solver_iterations_max = std::max(stats_.solver_iterations_max, pressure_stats.iterations);
  if (stats_.courant > courant_limit_) {
    std::ostringstream why;
    why << "Courant number " << stats_.courant << " exceeded " << courant_limit_ << " at step " << stats_.steps
        << " (t = " << time() << " s): a particle moved farther in one step than the " << courant_limit_
        << " wall layers of the thinnest wall; reduce time.dt";
    throw SimulationFailure(why.str());
  }
}

double Simulation::fastest_fluid_speed() const {
  const long n = static_cast<long>(particles_.size());
  double fastest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : fastest)
  for (long i = 0; i < n; ++i) {
    if (particles_.is_fluid(i)) fastest = std::max(fastest, particles_.velocity[i].norm());
  }
  return fastest;
}

}  // namespace mps
