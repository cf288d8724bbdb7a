# The installed prefix on its own (cmake/install.cmake): mps, the plugin, the pvpython module, the cases.
add_test(NAME integration.install_prefix
  COMMAND ${MPS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix_check.py ${CMAKE_COMMAND}
          ${CMAKE_BINARY_DIR} $<TARGET_FILE:ParaView::pvpython>)
set_tests_properties(integration.install_prefix PROPERTIES LABELS integration TIMEOUT 300)
