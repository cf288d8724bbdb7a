#include "scene/scene_builder.hpp"

#include <sstream>

#include "model/errors.hpp"
#include "scene/lattice_scene.hpp"

namespace mps {

namespace {

bool inside_tank(const TankSpec& tank, const Vec3& x, int dimension) {
  for (int a = 0; a < dimension; ++a) {
    const bool open_above = a == dimension - 1 && tank.open_top;
    if (x[a] < tank.min[a] || (x[a] > tank.max[a] && !open_above)) return false;
  }
  return true;
}

// The case's name of the shape that holds x: its fluid box, else its fluid meshes.
std::string fluid_shape_at(const CaseSpec& spec, const Vec3& x) {
  for (std::size_t i = 0; i < spec.fluid_boxes.size(); ++i) {
    const auto& box = spec.fluid_boxes[i];
    bool inside = true;
    for (int a = 0; a < spec.dimension; ++a) inside = inside && x[a] >= box.min[a] && x[a] <= box.max[a];
    if (inside) return "geometry.fluid_boxes." + std::to_string(i);
  }
  return "geometry.fluid_meshes";
}

}  // namespace

Particles build_particles(const CaseSpec& spec) {
  LatticeScene scene(spec);
  for (const auto& t : spec.tanks) scene.add_tank(t);
  for (const auto& s : spec.solid_boxes) scene.add_solid(s);
  for (const auto& f : spec.fluid_boxes) scene.add_fluid(f);
  return scene.particles();
}

void check_fluid_inside_tanks(const CaseSpec& spec, const Particles& particles, const std::string& source) {
  if (spec.tanks.empty()) return;
  std::size_t outside = 0, first = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!particles.is_fluid(i)) continue;
    bool held = false;
    for (const auto& tank : spec.tanks) held = held || inside_tank(tank, particles.position[i], spec.dimension);
    if (!held && outside++ == 0) first = i;
  }
  if (outside == 0) return;
  const Vec3& x = particles.position[first];
  std::ostringstream why;
  why << source << ": " << fluid_shape_at(spec, x) << ": " << outside
      << " fluid particles lie outside every tank (the first at (" << x[0] << ", " << x[1];
  if (spec.dimension == 3) why << ", " << x[2];
  why << ")): fluid outside the tanks falls out of the scene; keep the fluid inside geometry.tanks";
  throw InputError(why.str());
}

}  // namespace mps
