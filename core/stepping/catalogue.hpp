// The solver's catalogue: every model by its name (the names are a contract,
// DESIGN.md), with the equation it implements. The one place that maps names
// to implementations; the time step only talks to the interfaces.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "model/case_spec.hpp"
#include "collision/collision_model.hpp"
#include "operators/free_surface.hpp"
#include "kernels/kernel.hpp"
#include "operators/lambda_model.hpp"
#include "pressure/pressure_formulation.hpp"
#include "operators/pressure_gradient.hpp"
#include "turbulence/turbulence_model.hpp"
#include "operators/viscous_laplacian.hpp"
#include "pressure/wall_pressure.hpp"

namespace mps {

struct CatalogueEntry {
  std::string name;
  std::string description;  // equation number and paper
};

struct CatalogueCategory {
  std::string name;  // the case file's key under "solver"
  std::vector<CatalogueEntry> entries;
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

// Names must have been checked against catalogue_names() (the case reader does).
SolverModels make_models(const SolverSpec& spec, double l0, int dimension);
std::unique_ptr<Kernel> make_kernel(const std::string& name, int dimension);

}  // namespace mps
