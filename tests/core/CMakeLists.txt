# One executable per fact family; each TEST is registered with CTest on its own.
function(mps_core_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE mps_core GTest::gtest_main)
  gtest_discover_tests(${name} TEST_PREFIX "core." DISCOVERY_TIMEOUT 30)
endfunction()

mps_core_test(lattice_sums_test)
mps_core_test(operators_test)
mps_core_test(case_reader_test)
