# The mps command on real cases, checked by scripts that read its output with VTK (pvpython).
set(MPS_CASES "${PROJECT_SOURCE_DIR}/cases")

add_test(NAME integration.hydrostatic_2d_bottom_pressure
  COMMAND ParaView::pvpython ${CMAKE_CURRENT_SOURCE_DIR}/hydrostatic_check.py $<TARGET_FILE:mps>
          ${MPS_CASES}/hydrostatic/case.json ${MPS_TEST_OUTPUT}/hydrostatic_2d 0.03)
add_test(NAME integration.hydrostatic_3d_bottom_pressure
  COMMAND ParaView::pvpython ${CMAKE_CURRENT_SOURCE_DIR}/hydrostatic_check.py $<TARGET_FILE:mps>
          ${MPS_CASES}/hydrostatic_3d/case.json ${MPS_TEST_OUTPUT}/hydrostatic_3d 0.05)
add_test(NAME integration.bad_input_exits_2_and_writes_nothing
  COMMAND ${MPS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_check.py $<TARGET_FILE:mps>
          ${MPS_CASES}/hydrostatic/case.json ${MPS_TEST_OUTPUT}/bad_input)
set_tests_properties(integration.hydrostatic_2d_bottom_pressure integration.hydrostatic_3d_bottom_pressure
  PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};OMP_NUM_THREADS=1")
