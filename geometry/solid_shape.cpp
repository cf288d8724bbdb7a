#include "solid_shape.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <sstream>

#include "model/errors.hpp"

namespace mps::geometry {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using SideOf = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
using Tree = SideOf::AABB_tree;

namespace {

std::string near(const Point& p) {
  std::ostringstream s;
  s << "near (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

Mesh mesh_of(const TriangleSoup& soup, const std::string& name) {
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for (const auto& p : soup.points) points.emplace_back(p.x(), p.y(), p.z());
  auto faces = soup.faces;
  // STL stores each triangle on its own: merging equal corners is what connects them.
  PMP::repair_polygon_soup(points, faces);
  PMP::orient_polygon_soup(points, faces);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
  if (mesh.number_of_faces() == 0) throw InputError(name + ": no usable face (all degenerate)");
  if (!CGAL::is_triangle_mesh(mesh)) PMP::triangulate_faces(mesh);
  return mesh;
}

std::size_t border_edges(const Mesh& mesh, Point& where) {
  std::size_t count = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_border(h)) continue;
    if (count++ == 0) where = mesh.point(mesh.source(h));
  }
  return count;
}

// Fills every hole that stitching did not close, with CGAL's hole triangulation.
void close_holes(Mesh& mesh) {
  PMP::stitch_borders(mesh);
  std::vector<Mesh::Halfedge_index> borders;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(borders));
  for (auto h : borders) PMP::triangulate_hole(mesh, h, CGAL::Emptyset_iterator());
}

// Closed and free of self-intersections, or mended when asked: else an InputError saying what and where.
void check_bounds_a_volume(Mesh& mesh, const std::string& name, bool repair, std::vector<std::string>& warnings) {
  Point where;
  if (const std::size_t open = border_edges(mesh, where)) {
    const std::string problem = "not closed: " + std::to_string(open) + " border edges, e.g. " + near(where);
    if (!repair) throw InputError(name + ": " + problem + " (set \"repair\": true to fill the holes)");
    close_holes(mesh);
    if (const std::size_t left = border_edges(mesh, where)) {
      throw InputError(name + ": " + problem + "; repair left " + std::to_string(left) + " border edges");
    }
    warnings.push_back(name + ": was " + problem + "; holes filled by repair");
  }
  if (PMP::does_self_intersect(mesh)) {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(mesh, std::back_inserter(pairs));
    const Point at = mesh.point(mesh.target(mesh.halfedge(pairs.front().first)));
    const std::string problem =
        "self-intersecting: " + std::to_string(pairs.size()) + " pairs of faces cross, e.g. " + near(at);
    if (!repair) throw InputError(name + ": " + problem + " (set \"repair\": true to try CGAL's repair)");
    PMP::experimental::remove_self_intersections(mesh);
    if (PMP::does_self_intersect(mesh) || border_edges(mesh, where)) {
      throw InputError(name + ": " + problem + "; repair could not remove them");
    }
    warnings.push_back(name + ": was " + problem + "; repaired");
  }
}

}  // namespace

struct SolidShape::Impl {
  Mesh mesh;
  Tree tree;
  SideOf side;
  explicit Impl(Mesh m)
      : mesh(std::move(m)), tree(faces(mesh).first, faces(mesh).second, mesh), side(tree) {
    tree.accelerate_distance_queries();
  }
};

SolidShape::SolidShape(const TriangleSoup& soup, const std::string& name, bool repair,
                       std::vector<std::string>& warnings)
    : name_(name) {
  Mesh mesh = mesh_of(soup, name);
  check_bounds_a_volume(mesh, name, repair, warnings);
  // Outward faces: the normals of the wall particles come from them.
  PMP::orient_to_bound_a_volume(mesh);
  impl_ = std::make_unique<Impl>(std::move(mesh));
  const auto box = impl_->tree.bbox();
  box_min_ = Vec3(box.xmin(), box.ymin(), box.zmin());
  box_max_ = Vec3(box.xmax(), box.ymax(), box.zmax());
}

SolidShape::~SolidShape() = default;
SolidShape::SolidShape(SolidShape&&) noexcept = default;

std::size_t SolidShape::triangles() const { return impl_->mesh.number_of_faces(); }

bool SolidShape::contains(const Vec3& x) const {
  return impl_->side(Point(x.x(), x.y(), x.z())) == CGAL::ON_BOUNDED_SIDE;
}

SurfaceProbe SolidShape::probe(const Vec3& x) const {
  const Point p(x.x(), x.y(), x.z());
  const auto [closest, face] = impl_->tree.closest_point_and_primitive(p);
  SurfaceProbe out;
  out.inside = impl_->side(p) == CGAL::ON_BOUNDED_SIDE;
  out.distance = std::sqrt(CGAL::squared_distance(p, closest));
  const auto n = PMP::compute_face_normal(face, impl_->mesh);
  out.normal = Vec3(n.x(), n.y(), n.z());
  return out;
}

}  // namespace mps::geometry
