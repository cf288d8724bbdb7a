# `cmake --install build --prefix PREFIX` lays the project out as ParaView lays out its own:
#   PREFIX/bin/mps and PREFIX/lib/libmps_core.so, libmps_geometry.so, libmpsFilters.so
#     (ParaView's and VTK's libraries are the system's; ParaView's plugin build adds libmpsFiltersCS.a,
#     the wrapping archive linked into the plugin, of no use at run time);
#   PREFIX/lib/paraview-5.11/plugins/MPSPlugin/MPSPlugin.so and lib/paraview-5.11/plugins/MPSPlugin.plugins
#     (paraview_plugin_build in vtk_filters/CMakeLists.txt installs both);
#   PREFIX/lib/python3/dist-packages/mps_pipeline.py, in ParaView's own Python folder (PARAVIEW_PYTHONPATH);
#   PREFIX/share/mps/cases, data and scripts/with_display.sh: the case scripts reach the reference data
#     and the display wrapper as cases/../data and cases/../scripts, in the repository as installed.
# tests/install/install_prefix_check.py installs into a temporary prefix and runs from there.
install(TARGETS mps RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(TARGETS mps_core mps_geometry LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES vtk_filters/pvpython/mps_pipeline.py DESTINATION "${PARAVIEW_PYTHONPATH}")

set(mps_share "${CMAKE_INSTALL_DATADIR}/mps")
install(DIRECTORY cases data DESTINATION "${mps_share}" USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)
install(PROGRAMS scripts/with_display.sh DESTINATION "${mps_share}/scripts")
