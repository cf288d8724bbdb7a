#include "shape_placement.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace mps::geometry {

void place(TriangleSoup& soup, const ShapeSource& shape) {
  const double to_rad = M_PI / 180.0;
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(shape.rotate_deg.z() * to_rad, Vec3::UnitZ()) *
                                    Eigen::AngleAxisd(shape.rotate_deg.y() * to_rad, Vec3::UnitY()) *
                                    Eigen::AngleAxisd(shape.rotate_deg.x() * to_rad, Vec3::UnitX()))
                                       .toRotationMatrix();
  for (auto& p : soup.points) p = rotation * (shape.scale * p) + shape.translate;
}

}  // namespace mps::geometry
