// The implicit pressure of the PPE family: assemble the Laplacian of eq. 14 over
// fluid and wall particles, Dirichlet p = 0 on the free surface (eq. 31), solve,
// and clip negative pressure (EQUATIONS.md section C).
//
// Walls that continue the fluid's field (PressureContext::walls_continue_fluid, wall_pressure.hpp):
// a wall particle's row is then the hydrostatic continuation that the gradient will read,
// sum_f a_wf (p_w - p_f) = sum_f a_wf rho g.(r_w - r_f) over its fluid neighbours f (a_wf the
// Laplacian's coefficient; a wall without fluid neighbours has no row and reads 0), whatever the
// free-surface rule says of the wall. Since a_wf = a_fw the matrix stays symmetric. The hydrostatic
// field is then the solution on the still lattice only if the source reads no compression at the
// wall, so the walls' predicted velocity in it is u_w + dt g: the velocity that the continued field's
// gradient, rho g, takes back to u_w (the fluid's u* = u + dt g there). A fluid particle moving
// into the wall still reads as compression.
//
// solver.poisson_moment = hydrostatic: eq. 14 applied to a linear field p_j - p_i = grad p . r_ij
// gives (2d/n0) grad p . sum_j w_ij r_ij, the field's gradient times the neighbourhood's first
// moment, which is zero on the lattice and not once particles move. For the hydrostatic field
// (grad p = rho g) that error is a source of its own: an ordinary disorder of the bulk makes the
// solved pressure depart from hydrostatic by a field that pushes the particles further (a still
// tank at water's viscosity then stops at 4.2 s, issue 7). The option moves the hydrostatic
// field's moment to the right-hand side of every fluid row, sum_j a_ij (p_i - p_j) = (source) +
// sum_j a_ij rho g.(r_i - r_j), as the continued wall rows above do, so that the hydrostatic
// field solves the rows of a still fluid on any arrangement; it leaves the matrix (and its
// symmetry) alone and only the part of the pressure that is not hydrostatic sees eq. 14's error.
#pragma once
#include <memory>

#include "linear_solvers/linear_solver.hpp"
#include "parallel/particle_shares.hpp"
#include "pressure/poisson_source.hpp"
#include "pressure/pressure_formulation.hpp"
#include "pressure/sort_row_entries.hpp"

namespace mps {

struct PoissonOptions {
  bool at_predicted_positions = true;  // PND sources: r*; divergence sources: r^n
  bool warm_start = true;              // start the solver from the last pressure
  double compressibility = 0.0;        // alpha [1/Pa]: the (alpha/dt^2) p term of [mps.c]
  bool hydrostatic_moment = false;     // solver.poisson_moment = hydrostatic (the header)
};

class PoissonPressure final : public PressureFormulation {
 public:
  PoissonPressure(std::unique_ptr<PoissonSource> source, std::unique_ptr<LinearSolver> solver,
                  PoissonOptions options);
  bool evaluates_at_predicted_positions() const override { return options_.at_predicted_positions; }
  PressureStats compute(PressureContext& context) override;
  bool solves_linear_system() const override { return true; }

 private:
  void number_unknowns(const PressureContext& context);
  void assemble(const PressureContext& context);
  // The context whose source sees the walls' predicted velocity (walls_continue_fluid), else context.
  PressureContext source_context(const PressureContext& context);

  std::unique_ptr<PoissonSource> source_;
  std::unique_ptr<LinearSolver> solver_;
  PoissonOptions options_;
  // Reused each step: no allocation once the sizes have settled.
  std::vector<int> row_of_;
  std::vector<int> particle_of_row_;
  std::vector<double> source_values_;
  std::vector<Vec3> source_velocity_;  // u*, the walls' u_w + dt g (walls_continue_fluid)
  // A row's entries before they are sorted, and the sort's scratch, per thread (a cache line apart:
  // each thread writes its lists' sizes row after row).
  struct alignas(64) RowEntries {
    std::vector<RowEntry> list;
    std::vector<RowEntry> scratch;
  };
  std::vector<RowEntries> row_entries_;
  // Each loop of assemble() its own shares: counting a row's entries and filling it weigh the
  // rows differently (the fill also sorts and computes weights), so shares balanced on the two
  // loops' sum left each loop's end waiting.
  ParticleShares count_shares_, fill_shares_;
  SparseMatrix matrix_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd solution_;
};

}  // namespace mps
