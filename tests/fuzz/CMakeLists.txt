# libFuzzer targets of the case reader and the mesh readers (issue 8), built only in the
# MPS_HARDENING configuration (cmake/hardening.cmake). Each test fuzzes for MPS_FUZZ_SECONDS
# (60) from seeds: the hostile-input corpus, the project's cases and test meshes. Label "fuzz".
set_property(DIRECTORY PROPERTY LABELS hardening)  # every test here, beside its own label fuzz
if(NOT MPS_HARDENING)
  return()
endif()
set(MPS_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test runs (libFuzzer -max_total_time)")
set(seeds ${PROJECT_SOURCE_DIR}/tests/hostile_input/corpus ${PROJECT_SOURCE_DIR}/tests/checkpoint
          ${PROJECT_SOURCE_DIR}/tests/geometry/data ${PROJECT_SOURCE_DIR}/cases/hydrostatic
          ${PROJECT_SOURCE_DIR}/cases/hydrostatic_3d)
add_executable(fuzz_case_reader fuzz_case_reader.cpp)
target_link_libraries(fuzz_case_reader PRIVATE mps_core)
add_executable(fuzz_mesh_reader fuzz_mesh_reader.cpp)
target_link_libraries(fuzz_mesh_reader PRIVATE mps_geometry)
foreach(reader case mesh)
  target_link_options(fuzz_${reader}_reader PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${reader}_reader_runs_without_a_finding
    COMMAND ${MPS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.py $<TARGET_FILE:fuzz_${reader}_reader>
            ${MPS_TEST_OUTPUT}/fuzz_${reader}_reader ${MPS_FUZZ_SECONDS} ${reader} ${seeds})
  set_tests_properties(fuzz.${reader}_reader_runs_without_a_finding PROPERTIES LABELS "fuzz" TIMEOUT 600)
endforeach()
