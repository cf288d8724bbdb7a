#include "run_summary.h"

#include <omp.h>

nlohmann::json run_summary(const mps::Simulation& simulation, const std::string& status, double wall_time_s,
                           double output_s) {
  const auto& p = simulation.particles();
  const auto& stats = simulation.statistics();
  nlohmann::json s;
  s["status"] = status;
  s["case"] = simulation.spec().name;
  s["dimension"] = p.dimension;
  s["l0"] = simulation.spec().l0;
  s["dt"] = simulation.spec().time.dt;
  const std::size_t fluid = p.count(mps::ParticleType::fluid);
  s["particles"] = {{"fluid", fluid},
                    {"wall", p.count(mps::ParticleType::wall)},
                    {"dummy", p.count(mps::ParticleType::dummy)},
                    {"lost", p.count(mps::ParticleType::lost)},
                    {"total", p.size()}};
  s["steps"] = stats.steps;
  s["simulated_time_s"] = simulation.time();
  s["wall_time_s"] = wall_time_s;
  s["threads"] = omp_get_max_threads();
  double step_time = 0.0;
  nlohmann::json phases = nlohmann::json::object();
  const auto& timed = simulation.timer().seconds();
  const auto seconds_of = [&](const std::string& key) {
    const auto found = timed.find(key);
    return found == timed.end() ? 0.0 : found->second;
  };
  for (const auto& [name, seconds] : timed) {
    if (name.rfind(mps::Simulation::model_time_key(""), 0) == 0) continue;  // a model's time, within the phases
    phases[name] = seconds;
    step_time += seconds;
  }
  phases["output"] = output_s;
  s["phases_s"] = phases;
  // The models the case runs and their share of the step time (the pressure's without its linear solve).
  nlohmann::json models = nlohmann::json::object();
  for (const auto& [category, name] : simulation.active_models()) {
    double seconds = category == "linear_solver" ? seconds_of("pressure_solve")
                                                 : seconds_of(mps::Simulation::model_time_key(category));
    if (category == "pressure") seconds -= seconds_of("pressure_solve");
    models[category] = {{"name", name}, {"share_of_step_time", step_time > 0.0 ? seconds / step_time : 0.0}};
  }
  s["models"] = models;
  s["warnings"] = simulation.warnings();
  // Solves that missed their tolerance: a stopped run has one; a run that went on ("warn") says so.
  s["unconverged_solves"] = stats.unconverged_solves;
  s["worst_unconverged_solve"] =
      stats.unconverged_solves == 0
          ? nlohmann::json(nullptr)
          : nlohmann::json{{"relative_residual", stats.worst_unconverged_residual}, {"step", stats.worst_unconverged_step}};
  if (const std::string solves = simulation.unconverged_solves_warning(); !solves.empty()) s["warnings"].push_back(solves);
  s["unsettled_collision_steps"] = stats.unsettled_collision_steps;
  if (const std::string c = simulation.unsettled_collisions_warning(); !c.empty()) s["warnings"].push_back(c);
  // All particles (fluid, wall, dummy) take part in every step; the fluid-only rate is given too.
  const double particle_steps = static_cast<double>(p.size()) * static_cast<double>(stats.steps);
  s["particle_steps_per_second"] = step_time > 0.0 ? particle_steps / step_time : 0.0;
  s["fluid_particle_steps_per_second"] =
      step_time > 0.0 ? static_cast<double>(fluid) * static_cast<double>(stats.steps) / step_time : 0.0;
  s["max_courant"] = stats.max_courant;
  // How often the Verlet list was built anew (neighbour_search.hpp), in this process's steps.
  // The pairs of the last step's list and Verlet list, per particle (the benchmark's bytes-moved model).
  const double per_particle = p.size() > 0 ? 1.0 / static_cast<double>(p.size()) : 0.0;
  s["neighbour_searches"] = {
      {"searches", simulation.neighbour_searches()},
      {"requests", simulation.neighbour_requests()},
      {"pairs_per_particle", static_cast<double>(simulation.neighbours().pair_count()) * per_particle},
      {"verlet_pairs_per_particle", static_cast<double>(simulation.neighbours().verlet_pair_count()) * per_particle}};
  s["solver_iterations"] = {{"mean", stats.mean_solver_iterations()}, {"max", stats.solver_iterations_max}};
  const auto& sc = simulation.scales();
  s["reference"] = {{"n0", sc.number_density.n0},
                    {"n0_laplacian", sc.laplacian.n0},
                    {"lambda_laplacian_m2", sc.laplacian.lambda},
                    {"re_m", {sc.number_density.re, sc.gradient.re, sc.laplacian.re}}};
  return s;
}
