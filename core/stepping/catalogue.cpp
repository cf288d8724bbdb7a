#include "stepping/catalogue.hpp"

#include <cmath>
#include <functional>
#include <map>

#include "collision/dynamic_stabilisation.hpp"
#include "kernels/kernel_cubic_spline.hpp"
#include "kernels/kernel_gaussian.hpp"
#include "kernels/kernel_koshizuka.hpp"
#include "kernels/kernel_lee.hpp"
#include "kernels/kernel_shakibaeinia.hpp"
#include "linear_solvers/linear_solver_cholmod.hpp"
#include "linear_solvers/linear_solver_iterative.hpp"
#include "model/errors.hpp"
#include "pressure/poisson_pressure.hpp"
#include "pressure/poisson_source_divergence.hpp"
#include "pressure/poisson_source_highorder.hpp"
#include "pressure/pressure_eos.hpp"
#include "turbulence/turbulence_k_epsilon.hpp"
#include "turbulence/turbulence_sps_les.hpp"

namespace mps {

namespace {

// What a model's factory may use: the solver's settings and the case's scale and dimension.
struct ModelContext {
  const SolverSpec& spec;
  double l0;
  int dimension;
};

// One registry per category: name, equation, and how to make it from the solver's spec.
template <typename T>
struct Registry {
  struct Entry {
    std::string name;
    std::string description;
    std::function<std::unique_ptr<T>(const ModelContext&)> create;
  };
  std::string category;
  std::vector<Entry> entries;

  std::unique_ptr<T> make(const ModelContext& context, const std::string& name) const {
    for (const auto& e : entries) {
      if (e.name == name) return e.create(context);
    }
    throw InputError("solver." + category + ": unknown name '" + name + "'");
  }
  std::vector<CatalogueEntry> listing() const {
    std::vector<CatalogueEntry> listed;
    for (const auto& e : entries) listed.push_back({e.name, e.description});
    return listed;
  }
};

const Registry<LinearSolver>& linear_solvers();

const Registry<Kernel>& kernels() {
  static const Registry<Kernel> r{
      "kernel",
      {{"koshizuka", "eq. 3, Koshizuka & Oka 1996: w = re/r - 1",
        [](const ModelContext&) { return std::make_unique<KernelKoshizuka>(); }},
       {"gaussian", "eq. 4, Belytschko et al. 1996: (exp(-4 r^2/re^2) - exp(-4)) / (1 - exp(-4))",
        [](const ModelContext&) { return std::make_unique<KernelGaussian>(); }},
       {"lee", "eq. 5, Lee et al. 2011: (1 - r/re)^3 (1 + r/re)^3",
        [](const ModelContext&) { return std::make_unique<KernelLee>(); }},
       {"shakibaeinia", "eq. 6, Shakibaeinia & Jin 2010: (1 - r/re)^3",
        [](const ModelContext&) { return std::make_unique<KernelShakibaeinia>(); }},
       {"cubic_spline", "eq. 7, Shao & Lo 2003: cubic B-spline with h = re/2",
        [](const ModelContext& c) { return std::make_unique<KernelCubicSpline>(c.dimension); }}}};
  return r;
}

const Registry<PressureGradient>& gradients() {
  static const Registry<PressureGradient> r{
      "gradient",
      {{"standard", "eq. 12: (d/n0) sum (p_j - p_i) r_ij w / r^2",
        [](const ModelContext&) { return std::make_unique<GradientStandard>(); }},
       {"standard_corrected", "eq. 12 times M_i^-1, M_i = (d/n0) sum w r_ij r_ij^T / r^2: exact for linear p (Khayyer & Gotoh 2011)",
        [](const ModelContext&) { return std::make_unique<GradientStandardCorrected>(); }},
       {"pmin", "eq. 16, Koshizuka et al. 1998: p_j - min p, purely repulsive",
        [](const ModelContext&) { return std::make_unique<GradientPmin>(); }},
       {"repulsive_sum", "eq. 17, Lee et al. 2011: p_j + p_i, every pair repels",
        [](const ModelContext&) { return std::make_unique<GradientRepulsiveSum>(); }},
       {"sanchez_mondragon", "eq. 18, Sanchez-Mondragon 2016: eq. 16 plus the least-pressure partner's term",
        [](const ModelContext&) { return std::make_unique<GradientSanchezMondragon>(); }},
       {"khayyer_gotoh", "eq. 19, Khayyer & Gotoh 2008 (CMPS): (p_i + p_j) - (pmin_i + pmin_j), momentum-conserving",
        [](const ModelContext&) { return std::make_unique<GradientKhayyerGotoh>(); }}}};
  return r;
}

const Registry<ViscousLaplacian>& laplacians() {
  static const Registry<ViscousLaplacian> r{
      "laplacian",
      {{"standard", "eq. 14: (2d/(lambda n0)) sum (phi_j - phi_i) w",
        [](const ModelContext&) { return std::make_unique<LaplacianStandard>(); }},
       {"khayyer_gotoh", "eq. 20, Khayyer & Gotoh 2010/2012: (1/n0) sum phi_ij (w'' + (d-3) w'/r), lattice-calibrated",
        [](const ModelContext&) { return std::make_unique<LaplacianKhayyerGotoh>(); }},
       {"xu_jin", "eq. 21, Xu & Jin 2016: (d/n0) sum (phi_ij/r^2)((d+2) w + r w'), lattice-calibrated",
        [](const ModelContext&) { return std::make_unique<LaplacianXuJin>(); }}}};
  return r;
}

// The Poisson family: eq. 14's matrix with one of the sources of eqs. 25-28.
std::unique_ptr<PressureFormulation> make_poisson(const ModelContext& c, std::unique_ptr<PoissonSource> source,
                                                  bool at_predicted_positions) {
  const SolverSpec& s = c.spec;
  PoissonOptions options;
  options.at_predicted_positions = at_predicted_positions;
  options.warm_start = s.linear_solver.warm_start;
  options.compressibility = s.compressibility;
  options.hydrostatic_moment = s.poisson_moment == "hydrostatic";
  return std::make_unique<PoissonPressure>(std::move(source), linear_solvers().make(c, s.linear_solver.name),
                                           options);
}

const Registry<PressureFormulation>& pressures() {
  static const Registry<PressureFormulation> r{
      "pressure",
      {{"pnd", "eq. 25: Poisson equation with the number-density source, solved at r*",
        [](const ModelContext& c) {
          return make_poisson(c, std::make_unique<PoissonSourcePnd>(c.spec.relaxation), true);
        }},
       {"pnd_highorder", "eq. 26, Khayyer & Gotoh 2009: source from Dn/Dt (higher-order source), at r*",
        [](const ModelContext& c) {
          return make_poisson(c, std::make_unique<PoissonSourcePndHighOrder>(), true);
        }},
       {"divergence", "eq. 27, Tanaka & Masunaga 2010: (rho/dt) div u* - gamma (rho/dt^2)(n^k - n0)/n0, at r^n",
        [](const ModelContext& c) {
          return make_poisson(c, std::make_unique<PoissonSourceDivergence>(1.0, c.spec.gamma), false);
        }},
       {"mixed", "eq. 28, Lee et al. 2011: (1 - gamma)(rho/dt) div u* - gamma (rho/dt^2)(n^k - n0)/n0, at r^n",
        [](const ModelContext& c) {
          return make_poisson(c, std::make_unique<PoissonSourceDivergence>(1.0 - c.spec.gamma, c.spec.gamma),
                              false);
        }},
       {"eos", "eq. 29, WC-MPS (Shakibaeinia & Jin 2010): Tait equation, gamma = 7, c0 = solver.sound_speed",
        [](const ModelContext& c) { return std::make_unique<PressureEos>(c.spec.sound_speed); }}}};
  return r;
}

const Registry<LambdaModel>& lambdas() {
  static const Registry<LambdaModel> r{
      "lambda",
      {{"standard", "eq. 15: lattice sum of the initial arrangement",
        [](const ModelContext&) { return std::make_unique<LambdaStandard>(); }},
       {"corrected", "eq. 30, Sanchez-Mondragon 2016: lambda reduced by the predicted relative velocity",
        [](const ModelContext&) { return std::make_unique<LambdaCorrected>(); }}}};
  return r;
}

const Registry<FreeSurfaceRule>& free_surfaces() {
  static const Registry<FreeSurfaceRule> r{
      "free_surface",
      {{"pnd_beta", "eq. 31: n* < beta n0 => p = 0",
        [](const ModelContext& c) { return std::make_unique<FreeSurfacePndBeta>(c.spec.beta); }},
       {"neighbour_count",
        "Lee et al. 2011: n* < 0.80 n0, or n* < beta n0 with fewer than 0.85 N0 neighbours (Tanaka & Masunaga 2010)",
        [](const ModelContext& c) {
          return std::make_unique<FreeSurfaceNeighbourCount>(c.spec.beta, c.spec.radii.number_density, c.dimension);
        }}}};
  return r;
}

// Laminar flow needs no object (null: the step adds nothing).
const Registry<TurbulenceModel>& turbulences() {
  static const Registry<TurbulenceModel> r{
      "turbulence",
      {{"none", "laminar: no turbulence model", [](const ModelContext&) { return std::unique_ptr<TurbulenceModel>(); }},
       {"sps_les", "eqs. 35-37, sub-particle-scale LES: nu_t = (Cs l0)^2 |S|, Cs = 0.15",
        [](const ModelContext& c) { return std::make_unique<TurbulenceSpsLes>(c.l0); }},
       {"k_epsilon", "eqs. 38-41, standard k-epsilon (C_mu 0.09, sigma 1.0/1.3, C1 1.44, C2 1.92)",
        [](const ModelContext& c) {
          // Start at a 1% intensity of 1 m/s (k0 = 1.5e-4 m^2/s^2) with the mixing length l0:
          // eps0 = C_mu^(3/4) k0^(3/2) / l0. The flow's own production takes over within a few steps.
          const double k0 = 1.5e-4;
          return std::make_unique<TurbulenceKEpsilon>(k0, std::pow(0.09, 0.75) * std::pow(k0, 1.5) / c.l0);
        }}}};
  return r;
}

// Collision distances are in l0; the registry gets them scaled (see make_models).
const Registry<CollisionModel>& collisions() {
  static const Registry<CollisionModel> r{
      "collision",
      {{"none", "no collision step", [](const ModelContext&) { return std::unique_ptr<CollisionModel>(); }},
       {"koshizuka", "Koshizuka et al. 1998: inelastic pair collision closer than collision_distance l0",
        [](const ModelContext& c) {
          return std::make_unique<CollisionKoshizuka>(c.spec.collision_distance * c.l0, c.spec.restitution);
        }},
       {"wall_surface",
        "fluid pairs as koshizuka; the wall one fixed surface l0/2 in front of its first layer that no particle "
        "centre crosses (full (1 + e) bounce along the local wall normal, before the pressure and at the step's end)",
        [](const ModelContext& c) {
          return std::make_unique<CollisionWallSurface>(c.spec.collision_distance * c.l0, c.spec.restitution,
                                                        0.5 * c.l0, c.spec.radii.number_density * c.l0);
        }},
       {"dynamic_stabilisation",
        "after Tsuruta, Khayyer & Gotoh 2013 (constants as recalled): pairs closer than 0.9 l0 at the step's end get the velocity that "
        "restores 0.9 l0 within the step (fluid pairs share it, walls fixed); zero on the still lattice",
        [](const ModelContext& c) {
          // The DS paper's reference distance d = 0.9 l0, not collision_distance ([mps.c]'s 0.5).
          return std::make_unique<DynamicStabilisation>(0.9 * c.l0);
        }}}};
  return r;
}

// The pressure formulation's own wall values need no object (null: the step rewrites nothing).
const Registry<WallPressure>& wall_pressures() {
  static const Registry<WallPressure> r{
      "wall_pressure",
      {{"solved", "the wall particles' own Poisson rows (or eos)",
        [](const ModelContext&) { return std::unique_ptr<WallPressure>(); }},
       {"hydrostatic", "Adami et al. 2012 eq. 27, wall at rest: sum_f w (p_f + rho g.(r_w - r_f)) / sum_f w, not clipped",
        [](const ModelContext&) { return std::make_unique<WallPressureHydrostatic>(); }},
       {"hydrostatic_poisson",
        "hydrostatic, and the same continuation in the Poisson equation: wall rows sum_f a_wf (p_w - p_f) = "
        "sum_f a_wf rho g.(r_w - r_f) over the fluid neighbours, the walls' u* = u_w + dt g in the source",
        [](const ModelContext&) { return std::make_unique<WallPressureHydrostatic>(true); }}}};
  return r;
}

const Registry<LinearSolver>& linear_solvers() {
  static const Registry<LinearSolver> r{
      "linear_solver",
      {{"cg",
        "Eigen conjugate gradient, warm-started; preconditioner jacobi, incomplete_cholesky or "
        "two_level_aggregation (aggregates of coarse_cell l0, Galerkin coarse matrix, Gauss-Seidel smoothing)",
        [](const ModelContext& c) {
          const auto& ls = c.spec.linear_solver;
          static const std::map<std::string, Preconditioner> by_name = {
              {"jacobi", Preconditioner::jacobi},
              {"incomplete_cholesky", Preconditioner::incomplete_cholesky},
              {"two_level_aggregation", Preconditioner::two_level_aggregation}};
          return std::make_unique<LinearSolverConjugateGradient>(ls.tolerance, ls.max_iterations,
                                                                 by_name.at(ls.preconditioner), ls.coarse_cell * c.l0);
        }},
       {"cholmod", "SuiteSparse CHOLMOD supernodal Cholesky (direct)",
        [](const ModelContext&) { return std::make_unique<LinearSolverCholmod>(); }},
       {"bicgstab", "Eigen BiCGSTAB, Jacobi preconditioned, warm-started",
        [](const ModelContext& c) {
          const auto& ls = c.spec.linear_solver;
          return std::make_unique<LinearSolverBiCgStab>(ls.tolerance, ls.max_iterations);
        }}}};
  return r;
}

// A category whose choice is the SolverSpec member of its name (solver.<name> in the case file).
template <typename T>
CatalogueCategory category(const Registry<T>& registry, std::string SolverSpec::*member) {
  return {registry.category, "solver." + registry.category, member, registry.listing()};
}

}  // namespace

const std::vector<CatalogueCategory>& catalogue() {
  static const std::vector<CatalogueCategory> all = {
      category(kernels(), &SolverSpec::kernel),
      category(gradients(), &SolverSpec::gradient),
      category(laplacians(), &SolverSpec::laplacian),
      category(pressures(), &SolverSpec::pressure),
      category(lambdas(), &SolverSpec::lambda),
      category(free_surfaces(), &SolverSpec::free_surface),
      category(turbulences(), &SolverSpec::turbulence),
      category(collisions(), &SolverSpec::collision),
      // The linear solver is an object of its own in the case file ({"name": ..., "tolerance": ...}).
      {linear_solvers().category, "solver.linear_solver.name",
       [](SolverSpec& s) -> std::string& { return s.linear_solver.name; }, linear_solvers().listing()},
      category(wall_pressures(), &SolverSpec::wall_pressure),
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

std::unique_ptr<Kernel> make_kernel(const std::string& name, int dimension) {
  return kernels().make(ModelContext{SolverSpec{}, 1.0, dimension}, name);
}

SolverModels make_models(const SolverSpec& spec, double l0, int dimension) {
  const ModelContext context{spec, l0, dimension};
  SolverModels models;
  models.collision = collisions().make(context, spec.collision);
  models.kernel = kernels().make(context, spec.kernel);
  models.gradient = gradients().make(context, spec.gradient);
  models.laplacian = laplacians().make(context, spec.laplacian);
  models.pressure = pressures().make(context, spec.pressure);
  models.lambda = lambdas().make(context, spec.lambda);
  models.free_surface = free_surfaces().make(context, spec.free_surface);
  models.turbulence = turbulences().make(context, spec.turbulence);
  models.wall_pressure = wall_pressures().make(context, spec.wall_pressure);
  return models;
}

}  // namespace mps
