# Tests mirror the layers: core/ (GoogleTest unit tests of the solver),
# integration/ (the mps command on real cases), install/ (an installed prefix on its own),
# pvpython/ (the VTK layer in ParaView), validation/ (studies against experiments).
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(GoogleTest)

set(MPS_SYSTEM_PYTHON /usr/bin/python3)  # Debian's interpreter: the one that sees numpy
set(MPS_TEST_OUTPUT "${CMAKE_BINARY_DIR}/test_output")

add_subdirectory(core)
add_subdirectory(integration)
add_subdirectory(install)
add_subdirectory(geometry)
add_subdirectory(checkpoint)
add_subdirectory(hostile_input)
add_subdirectory(fuzz)
add_subdirectory(pvpython)
add_subdirectory(validation)
add_subdirectory(benchmarks)
