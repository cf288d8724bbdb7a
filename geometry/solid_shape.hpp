// A closed triangle surface bounding a solid (or a fluid region), checked and
// ready for the two questions the particle layers ask: is a point inside, and
// how far is it from the surface (with the outward normal there). CGAL answers
// both (Side_of_triangle_mesh and an AABB tree); CGAL stays inside the .cpp.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "triangle_soup.hpp"

namespace mps::geometry {

struct SurfaceProbe {
  bool inside = false;
  double distance = 0.0;             // to the surface
  Vec3 normal = Vec3::Zero();        // outward, of the nearest face
};

class SolidShape {
 public:
  // Refuses (InputError "NAME: not closed: N border edges, e.g. near (x, y, z)",
  // "NAME: self-intersecting: ...") a surface that bounds no volume, unless
  // repair is set: then CGAL's polygon mesh processing mends it and a line is
  // added to warnings.
  SolidShape(const TriangleSoup& soup, const std::string& name, bool repair, std::vector<std::string>& warnings);
  ~SolidShape();
  SolidShape(SolidShape&&) noexcept;

  const std::string& name() const { return name_; }
  Vec3 box_min() const { return box_min_; }
  Vec3 box_max() const { return box_max_; }
  std::size_t triangles() const;
  // Thread-safe: the particle layers ask from an OpenMP loop.
  SurfaceProbe probe(const Vec3& x) const;
  bool contains(const Vec3& x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string name_;
  Vec3 box_min_, box_max_;
};

}  // namespace mps::geometry
