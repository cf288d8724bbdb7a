#include "shape_loader.hpp"

#include "gmsh_surface_mesher.hpp"
#include "outline_prism.hpp"
#include "shape_file_reader.hpp"
#include "shape_placement.hpp"

namespace mps::geometry {

SolidShape load_shape(const ShapeSource& shape, double l0, int dimension, double deepest,
                      std::vector<std::string>& warnings) {
  // Two l0 per element on flat faces; curved ones are refined by curvature (gmsh_surface_mesher.cpp).
  const double mesh_size = 2.0 * l0 / shape.scale;
  const std::string name = shape.file.empty() ? shape.where : shape.file;
  TriangleSoup soup = shape.file.empty() ? mesh_polygon(shape.polygon, mesh_size, name)
                                         : read_shape_file(shape.file, mesh_size, dimension);
  place(soup, shape);
  if (dimension == 2) soup = outline_prism(soup, 2.0 * deepest + 10.0 * l0);
  return SolidShape(soup, name, shape.repair, warnings);
}

}  // namespace mps::geometry
