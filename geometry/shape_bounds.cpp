#include "shape_bounds.hpp"

#include "shape_file_reader.hpp"
#include "shape_placement.hpp"

namespace mps::geometry {

namespace {

Bounds bounds_of(const ShapeSource& shape, double l0, int dimension) {
  TriangleSoup soup;
  if (shape.file.empty()) {
    soup.points = shape.polygon;
  } else {
    soup = read_shape_file(shape.file, 2.0 * l0 / shape.scale, dimension);  // the mesh size of shape_loader.cpp
  }
  place(soup, shape);
  Bounds b;
  b.where = shape.where;
  b.min = b.max = soup.points.empty() ? shape.translate : soup.points[0];
  for (const auto& x : soup.points) {
    b.min = b.min.cwiseMin(x);
    b.max = b.max.cwiseMax(x);
  }
  if (dimension == 2) b.min.z() = b.max.z() = 0.0;
  return b;
}

}  // namespace

std::vector<Bounds> shape_bounds(const CaseSpec& spec) {
  std::vector<Bounds> all;
  for (const auto& s : spec.mesh_solids) all.push_back(bounds_of(s.shape, spec.l0, spec.dimension));
  for (const auto& f : spec.mesh_fluids) all.push_back(bounds_of(f.shape, spec.l0, spec.dimension));
  return all;
}

}  // namespace mps::geometry
