# The VTK layer: one VTK module (MPS::Filters, built against ParaView's VTK) used
# by the mps command and by the ParaView plugin, so both run a case the same way.

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES MPS::Filters
  PROVIDES_MODULES mps_modules
  ENABLE_TESTS OFF)
vtk_module_build(MODULES ${mps_modules} INSTALL_HEADERS OFF)  # installed for running, not for building on

add_subdirectory(mps_command)

# The ParaView plugin: lib/paraview-5.11/plugins/MPSPlugin/MPSPlugin.so in the build and in an
# installed prefix. ParaView (GUI and pvpython) loads it at start-up from a folder on PV_PLUGIN_PATH,
# or from the plugins file lib/paraview-5.11/plugins/MPSPlugin.plugins named by PV_PLUGIN_CONFIG_FILE
# (marked auto_load for an application that lists the file without forcing its plugins);
# pvpython also with LoadPlugin(path, ns=globals()). The file does not end in .xml: ParaView would
# read an .xml file in a folder on PV_PLUGIN_PATH as a plugin of its own.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS mps_plugins
  REQUIRES_MODULES mps_plugin_required)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  INSTALL_HEADERS OFF
  PLUGINS_FILE_NAME "MPSPlugin.plugins"
  AUTOLOAD MPSPlugin
  PLUGINS ${mps_plugins})
