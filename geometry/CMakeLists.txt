# Shapes to particle layers: CGAL (header-only, slow to compile: only
# shape_file_reader.cpp and solid_shape.cpp include it) and gmsh (with OpenCASCADE).
find_package(CGAL REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)

add_library(mps_geometry
  build_scene.cpp
  gmsh_session.cpp
  gmsh_surface_mesher.cpp
  mesh_file_check.cpp
  outline_prism.cpp
  particle_layers.cpp
  shape_file_reader.cpp
  shape_bounds.cpp
  shape_loader.cpp
  shape_placement.cpp
  solid_shape.cpp)
target_include_directories(mps_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(mps_geometry PUBLIC mps_core PRIVATE CGAL::CGAL ${GMSH_LIBRARY})
target_compile_options(mps_geometry PRIVATE -Wall -Wextra)
