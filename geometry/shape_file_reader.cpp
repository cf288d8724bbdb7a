#include "shape_file_reader.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "gmsh_surface_mesher.hpp"
#include "mesh_file_check.hpp"
#include "model/errors.hpp"

namespace mps::geometry {

namespace {

using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

TriangleSoup read_with_cgal(const std::string& path) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
  check_mesh_file_header(path);  // counts CGAL would trust (allocate) before reading
  if (!CGAL::IO::read_polygon_soup(path, points, faces, CGAL::parameters::verbose(false)) || faces.empty()) {
    throw InputError(path + ": not a readable " + lower_extension(path).substr(1) + " surface (no faces read)");
  }
  TriangleSoup soup;
  soup.faces = std::move(faces);
  soup.points.reserve(points.size());
  for (const auto& p : points) soup.points.emplace_back(p.x(), p.y(), p.z());
  check_triangle_soup(soup, path);
  return soup;
}

}  // namespace

TriangleSoup read_shape_file(const std::string& path, double mesh_size, int dimension) {
  if (!std::ifstream(path)) throw InputError(path + ": cannot open the geometry file (missing or unreadable)");
  const std::string ext = lower_extension(path);
  if (dimension == 2) {
    if (ext == ".geo") return mesh_outline_file(path, mesh_size);
    throw InputError(path + ": a 2D case takes a gmsh .geo outline or a polygon, not '" + ext + "'");
  }
  if (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off") return read_with_cgal(path);
  if (ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep") {
    return mesh_cad_surfaces(path, mesh_size);
  }
  throw InputError(path + ": unknown geometry format '" + ext +
                   "' (valid: .stl, .obj, .ply, .off, .step, .stp, .iges, .igs, .brep)");
}

}  // namespace mps::geometry
