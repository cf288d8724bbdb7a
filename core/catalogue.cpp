#include "catalogue.hpp"

#include <functional>

#include "errors.hpp"
#include "kernel_koshizuka.hpp"
#include "linear_solver_cholmod.hpp"
#include "linear_solver_iterative.hpp"
#include "poisson_pressure.hpp"

namespace mps {

namespace {

// One registry per category: name, equation, and how to make it from the solver's spec.
template <typename T>
struct Registry {
  struct Entry {
    std::string name;
    std::string description;
    std::function<std::unique_ptr<T>(const SolverSpec&)> create;
  };
  std::string category;
  std::vector<Entry> entries;

  std::unique_ptr<T> make(const SolverSpec& spec, const std::string& name) const {
    for (const auto& e : entries) {
      if (e.name == name) return e.create(spec);
    }
    throw InputError("solver." + category + ": unknown name '" + name + "'");
  }
  CatalogueCategory listing() const {
    CatalogueCategory c{category, {}};
    for (const auto& e : entries) c.entries.push_back({e.name, e.description});
    return c;
  }
};

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSpec& s);

const Registry<Kernel>& kernels() {
  static const Registry<Kernel> r{"kernel",
                                  {{"koshizuka", "eq. 3, Koshizuka & Oka 1996: w = re/r - 1",
                                    [](const SolverSpec&) { return std::make_unique<KernelKoshizuka>(); }}}};
  return r;
}

const Registry<PressureGradient>& gradients() {
  static const Registry<PressureGradient> r{
      "gradient",
      {{"standard", "eq. 12: (d/n0) sum (p_j - p_i) r_ij w / r^2",
        [](const SolverSpec&) { return std::make_unique<GradientStandard>(); }},
       {"pmin", "eq. 16, Koshizuka et al. 1998: p_j - min p, purely repulsive",
        [](const SolverSpec&) { return std::make_unique<GradientPmin>(); }},
       {"sanchez_mondragon", "eq. 18, Sanchez-Mondragon 2016: eq. 16 plus the least-pressure partner's term",
        [](const SolverSpec&) { return std::make_unique<GradientSanchezMondragon>(); }}}};
  return r;
}

const Registry<ViscousLaplacian>& laplacians() {
  static const Registry<ViscousLaplacian> r{
      "laplacian",
      {{"standard", "eq. 14: (2d/(lambda n0)) sum (phi_j - phi_i) w",
        [](const SolverSpec&) { return std::make_unique<LaplacianStandard>(); }}}};
  return r;
}

const Registry<PressureFormulation>& pressures() {
  static const Registry<PressureFormulation> r{
      "pressure",
      {{"pnd", "eq. 25: Poisson equation with the number-density source, solved at r*",
        [](const SolverSpec& s) {
          PoissonOptions options;
          options.at_predicted_positions = true;
          options.warm_start = s.linear_solver.warm_start;
          options.compressibility = s.compressibility;
          return std::make_unique<PoissonPressure>(std::make_unique<PoissonSourcePnd>(s.relaxation),
                                                   make_linear_solver(s.linear_solver), options);
        }}}};
  return r;
}

const Registry<LambdaModel>& lambdas() {
  static const Registry<LambdaModel> r{
      "lambda",
      {{"standard", "eq. 15: lattice sum of the initial arrangement",
        [](const SolverSpec&) { return std::make_unique<LambdaStandard>(); }},
       {"corrected", "eq. 30, Sanchez-Mondragon 2016: lambda reduced by the predicted relative velocity",
        [](const SolverSpec&) { return std::make_unique<LambdaCorrected>(); }}}};
  return r;
}

const Registry<FreeSurfaceRule>& free_surfaces() {
  static const Registry<FreeSurfaceRule> r{
      "free_surface",
      {{"pnd_beta", "eq. 31: n* < beta n0 => p = 0",
        [](const SolverSpec& s) { return std::make_unique<FreeSurfacePndBeta>(s.beta); }}}};
  return r;
}

// Turbulence models arrive with the catalogue issue; laminar flow needs no object.
struct NoTurbulence {};
const Registry<NoTurbulence>& turbulences() {
  static const Registry<NoTurbulence> r{"turbulence", {{"none", "laminar: no turbulence model", nullptr}}};
  return r;
}

// Collision distances are in l0; the registry gets them scaled (see make_models).
const Registry<CollisionModel>& collisions() {
  static const Registry<CollisionModel> r{
      "collision",
      {{"none", "no collision step", [](const SolverSpec&) { return std::unique_ptr<CollisionModel>(); }},
       {"koshizuka", "Koshizuka et al. 1998: inelastic pair collision closer than collision_distance l0",
        [](const SolverSpec& s) {
          return std::make_unique<CollisionKoshizuka>(s.collision_distance, s.restitution);
        }}}};
  return r;
}

const Registry<LinearSolver>& linear_solvers() {
  static const Registry<LinearSolver> r{
      "linear_solver",
      {{"cg", "Eigen conjugate gradient, Jacobi or incomplete-Cholesky preconditioned, warm-started",
        [](const SolverSpec& s) {
          const auto& ls = s.linear_solver;
          const Preconditioner pre = ls.preconditioner == "incomplete_cholesky" ? Preconditioner::incomplete_cholesky
                                                                                : Preconditioner::jacobi;
          return std::make_unique<LinearSolverConjugateGradient>(ls.tolerance, ls.max_iterations, pre);
        }},
       {"cholmod", "SuiteSparse CHOLMOD supernodal Cholesky (direct)",
        [](const SolverSpec&) { return std::make_unique<LinearSolverCholmod>(); }},
       {"bicgstab", "Eigen BiCGSTAB, Jacobi preconditioned, warm-started",
        [](const SolverSpec& s) {
          return std::make_unique<LinearSolverBiCgStab>(s.linear_solver.tolerance, s.linear_solver.max_iterations);
        }}}};
  return r;
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSpec& s) {
  SolverSpec spec;
  spec.linear_solver = s;
  return linear_solvers().make(spec, s.name);
}

}  // namespace

const std::vector<CatalogueCategory>& catalogue() {
  static const std::vector<CatalogueCategory> all = {
      kernels().listing(),   gradients().listing(),     laplacians().listing(),  pressures().listing(),
      lambdas().listing(),   free_surfaces().listing(), turbulences().listing(), collisions().listing(),
      linear_solvers().listing(),
  };
  return all;
}

std::vector<std::string> catalogue_names(const std::string& category) {
  for (const auto& c : catalogue()) {
    if (c.name != category) continue;
    std::vector<std::string> names;
    for (const auto& e : c.entries) names.push_back(e.name);
    return names;
  }
  return {};
}

std::unique_ptr<Kernel> make_kernel(const std::string& name) { return kernels().make(SolverSpec{}, name); }

SolverModels make_models(const SolverSpec& spec, double l0) {
  SolverModels models;
  SolverSpec scaled = spec;
  scaled.collision_distance = spec.collision_distance * l0;
  models.collision = collisions().make(scaled, spec.collision);
  models.kernel = kernels().make(spec, spec.kernel);
  models.gradient = gradients().make(spec, spec.gradient);
  models.laplacian = laplacians().make(spec, spec.laplacian);
  models.pressure = pressures().make(spec, spec.pressure);
  models.lambda = lambdas().make(spec, spec.lambda);
  models.free_surface = free_surfaces().make(spec, spec.free_surface);
  return models;
}

}  // namespace mps
