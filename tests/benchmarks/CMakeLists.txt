# Benchmark tools (they assert nothing: not tests); solver_benchmark.py runs core_round_trip, the
# others are run by hand (coarse_domains, team_barrier_cost: docs/performance.md, "Tools").
find_package(Threads REQUIRED)
add_executable(core_round_trip core_round_trip.cpp)
target_link_libraries(core_round_trip PRIVATE Threads::Threads)
target_compile_options(core_round_trip PRIVATE -Wall -Wextra)

add_executable(coarse_domains coarse_domains.cpp)
target_include_directories(coarse_domains PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core/linear_solvers)
target_link_libraries(coarse_domains PRIVATE mps_core)
target_compile_options(coarse_domains PRIVATE -Wall -Wextra)

add_executable(team_barrier_cost team_barrier_cost.cpp)
target_link_libraries(team_barrier_cost PRIVATE mps_core)
target_compile_options(team_barrier_cost PRIVATE -Wall -Wextra)

# A STREAM-like bandwidth probe; mps_basic_benchmark.py runs it (OpenMP as core/ finds it).
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_executable(stream_probe stream_probe.cpp)
target_link_libraries(stream_probe PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(stream_probe PRIVATE -Wall -Wextra)
