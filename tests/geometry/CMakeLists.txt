# geometry/: shape files to particle layers, and the solver on scenes built from them.
add_library(mps_test_shape_files STATIC shape_files.cpp)
target_link_libraries(mps_test_shape_files PUBLIC mps_geometry mps_core PRIVATE ${GMSH_LIBRARY})
target_include_directories(mps_test_shape_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${GMSH_INCLUDE_DIR})

# label: unit for tests of the layers alone (a fraction of a second each), integration for those that
# run the solver on the scene (seconds each).
function(mps_geometry_test name label)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE mps_test_shape_files mps_geometry GTest::gtest_main)
  gtest_discover_tests(${name} TEST_PREFIX "geometry." DISCOVERY_TIMEOUT 30 PROPERTIES LABELS ${label})
endfunction()

mps_geometry_test(particle_layers_test unit)
target_compile_definitions(particle_layers_test PRIVATE MPS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
mps_geometry_test(hydrostatic_from_stl_test integration)
target_compile_definitions(hydrostatic_from_stl_test PRIVATE MPS_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

add_test(NAME geometry.particles_command_refuses_an_open_stl
  COMMAND ${MPS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/particles_command_check.py $<TARGET_FILE:mps>
          ${MPS_TEST_OUTPUT}/particles_command)
set_tests_properties(geometry.particles_command_refuses_an_open_stl PROPERTIES LABELS integration)
mps_geometry_test(ship_deck_test integration)
target_compile_definitions(ship_deck_test PRIVATE MPS_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
