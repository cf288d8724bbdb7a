# Hostile input (issue 8): the corpus of malformed case files and meshes and malformed --set,
# each refused with exit 2 and one line. Under sanitizers: scripts/check_hardening.sh.
set_property(DIRECTORY PROPERTY LABELS hardening)  # every test here, beside its own label hostile_input
add_test(NAME hostile_input.corpus_exits_2_with_one_line
  COMMAND ${MPS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input_check.py $<TARGET_FILE:mps>
          ${MPS_TEST_OUTPUT}/hostile_input)
set_tests_properties(hostile_input.corpus_exits_2_with_one_line PROPERTIES LABELS "hostile_input" TIMEOUT 300)
