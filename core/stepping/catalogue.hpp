// The solver's catalogue: every model by its name (the names are a contract,
// DESIGN.md), with the equation it implements. The one place that maps names
// to implementations; the time step only talks to the interfaces. Its list of
// categories is the only one: the case reader, `mps list`, the run summary and
// the plugin's drop-downs (vtk_filters/plugin/) all take theirs from catalogue().
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "collision/collision_model.hpp"
#include "kernels/kernel.hpp"
#include "model/case_spec.hpp"
#include "operators/free_surface.hpp"
#include "operators/lambda_model.hpp"
#include "operators/pressure_gradient.hpp"
#include "operators/viscous_laplacian.hpp"
#include "pressure/pressure_formulation.hpp"
#include "pressure/wall_pressure.hpp"
#include "turbulence/turbulence_model.hpp"

namespace mps {

struct CatalogueEntry {
  std::string name;
  std::string description;  // equation number and paper
};

// A kind of model the case chooses by name (kernel, gradient, ..., wall_pressure).
struct CatalogueCategory {
  std::string name;  // the category's name in `mps list` and its key under "solver"
  std::string key;   // the case file's dotted key of the choice: solver.kernel, solver.linear_solver.name
  std::function<std::string&(SolverSpec&)> choice;  // the SolverSpec member that holds the choice
  std::vector<CatalogueEntry> entries;

  const std::string& chosen(const SolverSpec& spec) const { return choice(const_cast<SolverSpec&>(spec)); }
};

const std::vector<CatalogueCategory>& catalogue();
std::vector<std::string> catalogue_names(const std::string& category);

struct SolverModels {
  std::unique_ptr<Kernel> kernel;
  std::unique_ptr<PressureGradient> gradient;
  std::unique_ptr<ViscousLaplacian> laplacian;
  std::unique_ptr<PressureFormulation> pressure;
  std::unique_ptr<LambdaModel> lambda;
  std::unique_ptr<FreeSurfaceRule> free_surface;
  std::unique_ptr<CollisionModel> collision;  // null: none
  std::unique_ptr<TurbulenceModel> turbulence;  // null: laminar
  std::unique_ptr<WallPressure> wall_pressure;  // null: the pressure formulation's own wall values
};

// Each model (null ones included) with its category, for what treats them all alike: the
// checkpoint's fields of the models that carry some (simulation_state.cpp). The linear solver
// belongs to the pressure formulation.
template <typename Visit>
void for_each_model(const SolverModels& models, Visit visit) {
  visit("kernel", models.kernel.get());
  visit("gradient", models.gradient.get());
  visit("laplacian", models.laplacian.get());
  visit("pressure", models.pressure.get());
  visit("lambda", models.lambda.get());
  visit("free_surface", models.free_surface.get());
  visit("collision", models.collision.get());
  visit("turbulence", models.turbulence.get());
  visit("wall_pressure", models.wall_pressure.get());
}

// Names must have been checked against catalogue_names() (the case reader does).
SolverModels make_models(const SolverSpec& spec, double l0, int dimension);
std::unique_ptr<Kernel> make_kernel(const std::string& name, int dimension);

}  // namespace mps
