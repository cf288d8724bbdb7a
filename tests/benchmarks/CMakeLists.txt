# Tools the benchmark scripts beside them run (they assert nothing: not tests).
find_package(Threads REQUIRED)
add_executable(core_round_trip core_round_trip.cpp)
target_link_libraries(core_round_trip PRIVATE Threads::Threads)
target_compile_options(core_round_trip PRIVATE -Wall -Wextra)
