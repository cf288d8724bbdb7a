# Checkpoints and resume (issue 8): runs killed, terminated and starved of disk, resumed and
# compared with the uninterrupted run bit for bit. A few seconds on a 400-particle case.
set_property(DIRECTORY PROPERTY LABELS hardening)  # every test here, beside its own label checkpoint
add_test(NAME checkpoint.resumed_run_repeats_the_uninterrupted_one
  COMMAND ${MPS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/resume_after_kill_check.py $<TARGET_FILE:mps>
          ${CMAKE_CURRENT_SOURCE_DIR}/tiny_dam_break.json ${MPS_TEST_OUTPUT}/checkpoint)
set_tests_properties(checkpoint.resumed_run_repeats_the_uninterrupted_one PROPERTIES LABELS "checkpoint" TIMEOUT 300)
