#include "shape_files.hpp"

#include <gmsh.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "gmsh_session.hpp"

namespace mps::test {

std::string scratch_folder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / ("mps_geometry_test_" + name);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

void write_box_stl(const std::string& path, const Vec3& lo, const Vec3& hi) {
  const auto corner = [&](int i) { return Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()); };
  // Two triangles per face, corners numbered by their (x, y, z) bits.
  const std::array<std::array<int, 4>, 6> faces = {{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                    {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  std::ofstream out(path);
  out << "solid box\n";
  for (const auto& q : faces) {
    for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (int c : tri) out << "   vertex " << corner(c).x() << " " << corner(c).y() << " " << corner(c).z() << "\n";
      out << "  endloop\n endfacet\n";
    }
  }
  out << "endsolid box\n";
}

void write_sphere_step(const std::string& path, const Vec3& centre, double radius) {
  geometry::GmshSession session;
  gmsh::model::occ::addSphere(centre.x(), centre.y(), centre.z(), radius);
  gmsh::model::occ::synchronize();
  gmsh::write(path);
}

void write_tank_stl(const std::string& path, const Vec3& lo, const Vec3& hi, double wall) {
  geometry::GmshSession session;
  const Vec3 outer = lo - Vec3::Constant(wall);
  const Vec3 size = hi - lo + Vec3::Constant(2.0 * wall);
  const int box = gmsh::model::occ::addBox(outer.x(), outer.y(), outer.z(), size.x(), size.y(), hi.z() - outer.z());
  // The hole reaches above the rim so that the top is open.
  const int hole = gmsh::model::occ::addBox(lo.x(), lo.y(), lo.z(), hi.x() - lo.x(), hi.y() - lo.y(), 2.0 * size.z());
  gmsh::vectorpair result;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::cut({{3, box}}, {{3, hole}}, result, map);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", wall);
  gmsh::model::mesh::generate(2);
  gmsh::write(path);
}

}  // namespace mps::test
