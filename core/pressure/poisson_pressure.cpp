#include "pressure/poisson_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"
#include "parallel/particle_shares.hpp"
#include "parallel/resize_discarding.hpp"

namespace mps {

namespace {

// A wall particle whose row continues the fluid's field (the header's second paragraph).
bool continues_fluid(const PressureContext& context, std::size_t i) {
  return context.walls_continue_fluid && context.particles.type[i] == ParticleType::wall;
}

// Whether j enters row i: fluid and wall particles; a wall row that continues the fluid, the fluid.
bool couples(const PressureContext& context, std::size_t i, int j) {
  return context.particles.is_fluid(j) ||
         (context.particles.type[j] == ParticleType::wall && !continues_fluid(context, i));
}

bool has_fluid_neighbour(const PressureContext& context, std::size_t i) {
  const NeighbourSearch& nb = context.neighbours;
  for (std::size_t k = nb.begin(i); k < nb.end(i, context.scales.laplacian.re); ++k) {
    if (context.particles.is_fluid(nb.neighbour(k))) return true;
  }
  return false;
}

}  // namespace

PoissonPressure::PoissonPressure(std::unique_ptr<PoissonSource> source, std::unique_ptr<LinearSolver> solver,
                                 PoissonOptions options)
    : source_(std::move(source)), solver_(std::move(solver)), options_(options) {}

void PoissonPressure::number_unknowns(const PressureContext& context) {
  const Particles& particles = context.particles;
  row_of_.assign(particles.size(), -1);
  int rows = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const bool unknown = continues_fluid(context, i) ? has_fluid_neighbour(context, i)
                                                     : particles.carries_pressure(i) && !particles.free_surface[i];
    if (unknown) row_of_[i] = rows++;
  }
  // Allocated anew when they grow (the old contents are overwritten anyway), with 1/32 room.
  resize_discarding(particle_of_row_, rows, rows / 32);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (row_of_[i] >= 0) particle_of_row_[row_of_[i]] = static_cast<int>(i);
  }
}

// Row i, scaled by lambda_i rho so that the matrix is symmetric even with a per-particle
// lambda (eq. 30): sum_j (2d w_ij/n0)(p_i - p_j) + lambda_i rho alpha/dt^2 p_i = -lambda_i S_i.
// Dirichlet neighbours drop their column and keep their share of the diagonal. The rows of walls
// that continue the fluid: the header.
void PoissonPressure::assemble(const PressureContext& context) {
  const Particles& p = context.particles;
  const NeighbourSearch& nb = context.neighbours;
  const OperatorScale& lap = context.scales.laplacian;
  const double coefficient = 2.0 * p.dimension / lap.n0;
  const double compressibility = context.density * options_.compressibility / (context.dt * context.dt);
  const long rows = static_cast<long>(particle_of_row_.size());
  const long n = static_cast<long>(p.size());

  matrix_.resize(rows, rows);
  std::vector<int> row_length(rows + 1, 0);
  for_each_particle(count_shares_, n, [&](long i) {
    const int r = row_of_[i];
    if (r < 0) return;
    int count = 1;
    for (std::size_t k = nb.begin(i); k < nb.end(i, lap.re); ++k) {
      const int j = nb.neighbour(k);
      if (row_of_[j] >= 0 && couples(context, i, j)) ++count;
    }
    row_length[r + 1] = count;
  });
  for (long r = 0; r < rows; ++r) row_length[r + 1] += row_length[r];
  // A matrix with more entries than there is room for is allocated anew: Eigen would copy the old
  // entries into the larger arrays, holding both at once, and every entry is written below. The
  // 1/32 room spares the steps that follow a fresh allocation (its pages are new to the process).
  if (matrix_.data().allocatedSize() < row_length[rows]) {
    SparseMatrix fresh(rows, rows);
    fresh.reserve(row_length[rows] + row_length[rows] / 32);
    matrix_.swap(fresh);
  }
  matrix_.resizeNonZeros(row_length[rows]);
  std::copy(row_length.begin(), row_length.end(), matrix_.outerIndexPtr());
  rhs_.resize(rows);

  const PairWeights weight = nb.weights(context.kernel, lap.re);
  row_entries_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for_each_particle(fill_shares_, n, [&](long i) {
    const int r = row_of_[i];
    if (r < 0) return;
    std::vector<RowEntry>& entries = row_entries_[omp_get_thread_num()].list;
    int* columns = matrix_.innerIndexPtr() + row_length[r];
    double* values = matrix_.valuePtr() + row_length[r];
    entries.clear();
    const bool continuation = continues_fluid(context, i);
    const bool hydrostatic_moment = continuation || options_.hydrostatic_moment;
    double diagonal = continuation ? 0.0 : context.lambda[i] * compressibility;
    double rhs = continuation ? 0.0 : -context.lambda[i] * source_values_[i];
    for (std::size_t k = nb.begin(i); k < nb.end(i, lap.re); ++k) {
      const int j = nb.neighbour(k);
      if (!couples(context, i, j)) continue;
      const double a = coefficient * weight(p.position, i, k);
      diagonal += a;
      if (row_of_[j] >= 0) entries.emplace_back(row_of_[j], -a);
      if (hydrostatic_moment) rhs += a * context.density * context.gravity.dot(p.position[i] - p.position[j]);
    }
    entries.emplace_back(static_cast<int>(r), diagonal);
    sort_row_entries(entries, row_entries_[omp_get_thread_num()].scratch);
    for (std::size_t e = 0; e < entries.size(); ++e) {
      columns[e] = entries[e].first;
      values[e] = entries[e].second;
    }
    rhs_[r] = rhs;
  });
}

PressureContext PoissonPressure::source_context(const PressureContext& context) {
  if (!context.walls_continue_fluid) return context;
  source_velocity_ = context.velocity;
  for (std::size_t i = 0; i < source_velocity_.size(); ++i) {
    if (context.particles.type[i] == ParticleType::wall) source_velocity_[i] += context.dt * context.gravity;
  }
  return PressureContext{context.particles, context.neighbours, context.kernel, context.scales, context.lambda,
                         source_velocity_,  context.dt,         context.density, context.timer, context.gravity,
                         context.walls_continue_fluid};
}

PressureStats PoissonPressure::compute(PressureContext& context) {
  Particles& p = context.particles;
  {
    PhaseTimer::Scope scope(context.timer, "pressure_assembly");
    number_unknowns(context);
    source_->compute(source_context(context), source_values_);
    assemble(context);
    solution_.resize(static_cast<long>(particle_of_row_.size()));
    for (std::size_t r = 0; r < particle_of_row_.size(); ++r) {
      solution_[r] = options_.warm_start ? p.pressure[particle_of_row_[r]] : 0.0;
    }
  }
  PressureStats stats;
  {
    PhaseTimer::Scope scope(context.timer, "pressure_solve");
    if (!particle_of_row_.empty()) {
      const SolveStats solve = solver_->solve(LinearSystem{matrix_, rhs_, p.position, particle_of_row_}, solution_);
      stats.iterations = solve.iterations;
      stats.relative_residual = solve.relative_residual;
      stats.converged = solve.converged;
      stats.failure = solve.failure;
    }
  }
  // Diverged: the solver returned non-finite values (the step adds where it happened,
  // Simulation::fail). A finite solve that missed its tolerance is the step's to judge
  // (solver.linear_solver.on_unconverged).
  if (!std::isfinite(stats.relative_residual) || !solution_.allFinite()) {
    std::ostringstream why;
    why << "pressure solve diverged: the linear solver returned non-finite values (" << stats.iterations
        << " iterations)";
    throw SimulationFailure(why.str());
  }
  std::fill(p.pressure.begin(), p.pressure.end(), 0.0);
  for (std::size_t r = 0; r < particle_of_row_.size(); ++r) {
    p.pressure[particle_of_row_[r]] = std::max(0.0, solution_[r]);  // negative pressure clipped
  }
  return stats;
}

}  // namespace mps
