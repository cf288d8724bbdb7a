cmake_minimum_required(VERSION 3.16)
project(MPS VERSION 0.1 LANGUAGES C CXX)   # C is required by ParaView's CMake config (FindMPI / FindHDF5)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(BUILD_SHARED_LIBS "Build shared libraries (the ParaView plugin needs them)" ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CTest)
include(cmake/hardening.cmake)  # MPS_HARDENING: sanitizers and fuzz targets, off by default
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed, bin/mps finds the project's libraries in ../lib and they find each other beside
# themselves, so a prefix runs wherever it is put, without LD_LIBRARY_PATH (cmake/install.cmake).
file(RELATIVE_PATH mps_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${mps_bin_to_lib}" "$ORIGIN")

add_subdirectory(core)
add_subdirectory(geometry)        # CGAL + gmsh: shapes to particle layers
# ParaView brings the one VTK of the project; found here so that its targets
# (VTK::*, ParaView::pvpython) are visible to vtk_filters/ and tests/ alike.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager)
add_subdirectory(vtk_filters)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
include(cmake/install.cmake)      # cmake --install: mps, the plugin, the pvpython module, the cases
