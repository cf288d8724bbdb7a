# The VTK layer: one VTK module (MPS::Filters, built against ParaView's VTK) used
# by the mps command and by the ParaView plugin, so both run a case the same way.

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES MPS::Filters
  PROVIDES_MODULES mps_modules
  ENABLE_TESTS OFF)
vtk_module_build(MODULES ${mps_modules})

add_subdirectory(mps_command)
