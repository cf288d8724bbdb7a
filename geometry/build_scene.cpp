#include "build_scene.hpp"

#include <sstream>

#include "model/errors.hpp"
#include "particle_layers.hpp"
#include "scene/lattice_scene.hpp"
#include "shape_loader.hpp"

namespace mps::geometry {

namespace {

std::string overlap_warning(const std::string& what, std::size_t points) {
  // Warned, not refused: the walls keep their points as a solid's keep theirs, and the fluid inside
  // the tank is as asked; fluid beyond the walls is refused (check_fluid_inside_tanks).
  return what + ": overlaps a solid or a tank's walls; " + std::to_string(points) +
         " of its lattice points were left to the wall (the fluid inside is as asked)";
}

bool in_box(const Vec3& x, const Vec3& lo, const Vec3& hi, int dimension) {
  for (int a = 0; a < dimension; ++a) {
    if (x[a] < lo[a] || x[a] > hi[a]) return false;
  }
  return true;
}

// Drops the wall and dummy particles outside the region of interest (fluid is never dropped).
Scene keep_region_of_interest(const CaseSpec& spec, Scene all) {
  Scene kept;
  kept.particles.dimension = all.particles.dimension;
  kept.warnings = std::move(all.warnings);
  const auto& p = all.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i) && !in_box(p.position[i], spec.region_min, spec.region_max, spec.dimension)) continue;
    kept.particles.add(p.position[i], p.velocity[i], p.type[i]);
    kept.normal.push_back(all.normal[i]);
  }
  return kept;
}

}  // namespace

Scene build_scene(const CaseSpec& spec, const std::vector<SurfaceSolid>& surfaces) {
  if (!(spec.l0 > 0.0)) {
    std::ostringstream what;
    what << "l0 " << spec.l0 << ": the particle spacing must be positive";
    throw InputError(what.str());
  }
  for (const auto& s : surfaces) {
    if (s.wall_layers < 1 || s.wall_layers > 8 || s.dummy_layers < 0 || s.dummy_layers > 8) {
      throw InputError(s.name + ": " + std::to_string(s.wall_layers) + " wall and " + std::to_string(s.dummy_layers) +
                       " dummy layers (expected wall layers 1-8, dummy layers 0-8)");
    }
  }
  Scene scene;
  LatticeScene lattice(spec);
  NormalMap normals;
  for (const auto& t : spec.tanks) lattice.add_tank(t);
  for (const auto& s : spec.solid_boxes) lattice.add_solid(s);
  for (const auto& s : spec.mesh_solids) {
    const double deepest = (s.wall_layers + s.dummy_layers) * spec.l0;
    const SolidShape solid = load_shape(s.shape, spec.l0, spec.dimension, deepest, scene.warnings);
    add_solid_layers(lattice, solid, s.wall_layers, s.dummy_layers, normals);
  }
  for (const auto& s : surfaces) {
    const SolidShape solid(s.soup, s.name, s.repair, scene.warnings);
    add_solid_layers(lattice, solid, s.wall_layers, s.dummy_layers, normals);
  }
  for (std::size_t i = 0; i < spec.fluid_boxes.size(); ++i) {
    if (const std::size_t taken = lattice.add_fluid(spec.fluid_boxes[i])) {
      scene.warnings.push_back(overlap_warning("geometry.fluid_boxes." + std::to_string(i), taken));
    }
  }
  for (const auto& f : spec.mesh_fluids) {
    const SolidShape region = load_shape(f.shape, spec.l0, spec.dimension, spec.l0, scene.warnings);
    if (const std::size_t taken = add_fluid_fill(lattice, region, f.velocity)) {
      scene.warnings.push_back(overlap_warning(f.shape.where, taken));
    }
  }
  scene.particles = lattice.particles();
  scene.normal.assign(scene.particles.size(), Vec3::Zero());
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const auto n = normals.find(lattice.lattice().index_of(scene.particles.position[i]));
    if (n != normals.end() && !scene.particles.is_fluid(i)) scene.normal[i] = n->second;
  }
  if (spec.has_region_of_interest) return keep_region_of_interest(spec, std::move(scene));
  return scene;
}

}  // namespace mps::geometry
