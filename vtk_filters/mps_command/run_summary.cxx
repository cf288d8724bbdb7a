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
  for (const auto& [name, seconds] : simulation.timer().seconds()) {
    phases[name] = seconds;
    step_time += seconds;
  }
  phases["output"] = output_s;
  s["phases_s"] = phases;
  // All particles (fluid, wall, dummy) take part in every step; the fluid-only rate is given too.
  const double particle_steps = static_cast<double>(p.size()) * static_cast<double>(stats.steps);
  s["particle_steps_per_second"] = step_time > 0.0 ? particle_steps / step_time : 0.0;
  s["fluid_particle_steps_per_second"] =
      step_time > 0.0 ? static_cast<double>(fluid) * static_cast<double>(stats.steps) / step_time : 0.0;
  s["max_courant"] = stats.max_courant;
  s["solver_iterations"] = {{"mean", stats.mean_solver_iterations()}, {"max", stats.solver_iterations_max}};
  const auto& sc = simulation.scales();
  s["reference"] = {{"n0", sc.number_density.n0},
                    {"n0_laplacian", sc.laplacian.n0},
                    {"lambda_laplacian_m2", sc.laplacian.lambda},
                    {"re_m", {sc.number_density.re, sc.gradient.re, sc.laplacian.re}}};
  return s;
}
