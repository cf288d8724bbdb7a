# The solver library: no VTK. Eigen, SuiteSparse (CHOLMOD), OpenMP and a header-only JSON reader.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

add_library(mps_core
  binary_record.cpp
  case_reader.cpp
  cell_aggregation.cpp
  coarse_solver_by_domains.cpp
  catalogue.cpp
  checkpoint.cpp
  collision_model.cpp
  conjugate_gradient_team.cpp
  dynamic_stabilisation.cpp
  free_surface.cpp
  gravity_ramp.cpp
  json_fields.cpp
  eddy_viscosity_stress.cpp
  kernel_koshizuka.cpp
  lambda_model.cpp
  linear_solver_cholmod.cpp
  linear_solver_iterative.cpp
  loop_schedule.cpp
  neighbour_search.cpp
  particle_shares.cpp
  particles.cpp
  poisson_pressure.cpp
  poisson_source.cpp
  poisson_source_divergence.cpp
  poisson_source_highorder.cpp
  preconditioner_two_level_aggregation.cpp
  pressure_eos.cpp
  pressure_gradient.cpp
  presets.cpp
  probes.cpp
  reference_values.cpp
  run_limits.cpp
  lattice_scene.cpp
  scene_builder.cpp
  simulation.cpp
  simulation_state.cpp
  team_barrier.cpp
  time_step_limits.cpp
  turbulence_k_epsilon.cpp
  turbulence_sps_les.cpp
  velocity_operators.cpp
  viscous_laplacian.cpp
  wall_pressure.cpp)
target_include_directories(mps_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(mps_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                               PRIVATE ${CHOLMOD_LIBRARY})
target_compile_options(mps_core PRIVATE -Wall -Wextra)
