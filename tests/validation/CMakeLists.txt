# Validation against experiments: the issue-4 dam-break study at the coarse l0 = 0.024 m
# (about a minute on one thread), bounds widened by half.
set_property(DIRECTORY PROPERTY LABELS validation)  # every test here: ctest -L validation
add_test(NAME validation.dam_break_study_l0_0024
  COMMAND ParaView::pvpython ${CMAKE_CURRENT_SOURCE_DIR}/dam_break_study_check.py $<TARGET_FILE:mps>
          ${MPS_TEST_OUTPUT}/dam_break_study_l0_0024)
set_tests_properties(validation.dam_break_study_l0_0024 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
# SPHERIC Test 2 (issue 28) at l0 0.04 to 1.0 s against the l0 0.02 run (55 s on 2 quiet threads, 8 min loaded).
add_test(NAME validation.spheric_test2_l0_004
  COMMAND ParaView::pvpython ${CMAKE_CURRENT_SOURCE_DIR}/spheric_test2_check.py $<TARGET_FILE:mps>
          ${MPS_TEST_OUTPUT}/spheric_test2_l0_004)
set_tests_properties(validation.spheric_test2_l0_004 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 900)
