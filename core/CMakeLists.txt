# The solver library: no VTK. Eigen, SuiteSparse (CHOLMOD), OpenMP and a header-only JSON reader.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

# One folder per part of the solver, from the data model up to the time step; headers are included by
# their path from here (#include "model/particles.hpp").
add_library(mps_core
  # model/: the particles and the case as plain values, the errors
  model/particles.cpp
  model/cell_order.cpp
  # neighbours/: the cell-list neighbour search and its pair weights
  neighbours/neighbour_search.cpp
  # kernels/: weight functions w(r) and their lattice sums n0, lambda
  kernels/kernel_koshizuka.cpp kernels/reference_values.cpp
  # operators/: gradients, Laplacians, lambda, the free-surface rules
  operators/free_surface.cpp operators/lambda_model.cpp operators/pressure_gradient.cpp
  operators/velocity_operators.cpp operators/viscous_laplacian.cpp
  # pressure/: the pressure formulations: Poisson assembly and sources, eos, wall pressure
  pressure/poisson_pressure.cpp pressure/poisson_source.cpp pressure/poisson_source_divergence.cpp
  pressure/poisson_source_highorder.cpp pressure/pressure_eos.cpp pressure/wall_pressure.cpp
  # linear_solvers/: CG team, two-level preconditioner, coarse domains, CHOLMOD
  linear_solvers/cell_aggregation.cpp linear_solvers/coarse_solver_by_domains.cpp
  linear_solvers/conjugate_gradient_team.cpp linear_solvers/linear_solver_cholmod.cpp
  linear_solvers/linear_solver_iterative.cpp linear_solvers/preconditioner_two_level_aggregation.cpp
  # turbulence/: eddy-viscosity closures
  turbulence/eddy_viscosity_stress.cpp turbulence/turbulence_k_epsilon.cpp
  turbulence/turbulence_sps_les.cpp
  # collision/: collision and dynamic stabilisation
  collision/collision_model.cpp collision/dynamic_stabilisation.cpp
  # parallel/: the threads' barrier, shares and loop schedules
  parallel/loop_schedule.cpp parallel/particle_shares.cpp parallel/team_barrier.cpp
  # scene/: boxes to particles
  scene/lattice_scene.cpp scene/scene_builder.cpp
  # io/: case reader, presets, limits, checkpoints
  io/binary_record.cpp io/case_reader.cpp io/checkpoint.cpp io/json_fields.cpp io/presets.cpp
  io/run_limits.cpp
  # probes/: wall-pressure probes and water-height gauges
  probes/probe_kinds.cpp
  probes/probes.cpp
  probes/water_height.cpp
  # stepping/: the time step, the catalogue of models, time-step limits
  stepping/catalogue.cpp stepping/gravity_ramp.cpp stepping/simulation.cpp
  stepping/simulation_state.cpp stepping/simulation_reorder.cpp stepping/time_step_limits.cpp)
target_include_directories(mps_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(mps_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                               PRIVATE ${CHOLMOD_LIBRARY})
target_compile_options(mps_core PRIVATE -Wall -Wextra)
