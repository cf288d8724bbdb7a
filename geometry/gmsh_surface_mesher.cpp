#include "gmsh_surface_mesher.hpp"

#include <gmsh.h>

#include <functional>
#include <unordered_map>

#include "gmsh_session.hpp"
#include "model/errors.hpp"

namespace mps::geometry {

namespace {

constexpr int kTriangle = 2;  // gmsh's element type of 3-node triangles

// The 2D mesh of the current model as a soup: gmsh shares the nodes of curves
// between the faces they bound, so the soup is connected where the CAD is.
TriangleSoup surface_triangles(double mesh_size) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", mesh_size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.0);
  // 64 elements per 2 pi of curvature: chords stay within R (2 pi / 64)^2 / 6 ~ R / 600 of a curved face.
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 64);
  gmsh::model::mesh::generate(2);
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
  TriangleSoup soup;
  std::unordered_map<std::size_t, std::size_t> index;
  for (std::size_t n = 0; n < node_tags.size(); ++n) {
    index[node_tags[n]] = soup.points.size();
    soup.points.emplace_back(coords[3 * n], coords[3 * n + 1], coords[3 * n + 2]);
  }
  std::vector<std::size_t> element_tags, element_nodes;
  gmsh::model::mesh::getElementsByType(kTriangle, element_tags, element_nodes);
  for (std::size_t e = 0; e + 2 < element_nodes.size(); e += 3) {
    soup.faces.push_back({index.at(element_nodes[e]), index.at(element_nodes[e + 1]), index.at(element_nodes[e + 2])});
  }
  return soup;
}

// Runs a gmsh model build in a fresh session; gmsh's errors become one InputError line.
TriangleSoup meshed(const std::string& name, double mesh_size, const std::function<void()>& build) {
  GmshSession session;
  TriangleSoup soup;
  try {
    build();
    soup = surface_triangles(mesh_size);
  } catch (...) {
    throw InputError(name + ": " + GmshSession::last_error());
  }
  if (soup.faces.empty()) throw InputError(name + ": no surface to mesh in it");
  return soup;
}

}  // namespace

TriangleSoup mesh_cad_surfaces(const std::string& path, double mesh_size) {
  return meshed(path, mesh_size, [&] {
    gmsh::vectorpair shapes;
    gmsh::model::occ::importShapes(path, shapes);
    gmsh::model::occ::synchronize();
  });
}

TriangleSoup mesh_outline_file(const std::string& path, double mesh_size) {
  return meshed(path, mesh_size, [&] { gmsh::open(path); });
}

TriangleSoup mesh_polygon(const std::vector<Vec3>& corners, double mesh_size, const std::string& name) {
  return meshed(name, mesh_size, [&] {
    std::vector<int> points, lines;
    for (const auto& c : corners) points.push_back(gmsh::model::geo::addPoint(c.x(), c.y(), 0.0));
    for (std::size_t k = 0; k < points.size(); ++k) {
      lines.push_back(gmsh::model::geo::addLine(points[k], points[(k + 1) % points.size()]));
    }
    gmsh::model::geo::addPlaneSurface({gmsh::model::geo::addCurveLoop(lines)});
    gmsh::model::geo::synchronize();
  });
}

}  // namespace mps::geometry
