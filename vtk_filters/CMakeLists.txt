# The VTK layer: one VTK module (MPS::Filters, built against ParaView's VTK) used
# by the mps command and by the ParaView plugin, so both run a case the same way.

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES MPS::Filters
  PROVIDES_MODULES mps_modules
  ENABLE_TESTS OFF)
vtk_module_build(MODULES ${mps_modules})

add_subdirectory(mps_command)

# The ParaView plugin: build/lib/paraview-5.11/plugins/MPSPlugin/MPSPlugin.so,
# loaded in pvpython with LoadPlugin(path, ns=globals()).
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS mps_plugins
  REQUIRES_MODULES mps_plugin_required)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS ${mps_plugins})
