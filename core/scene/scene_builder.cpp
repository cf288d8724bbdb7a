#include "scene/scene_builder.hpp"

#include "scene/lattice_scene.hpp"

namespace mps {

Particles build_particles(const CaseSpec& spec) {
  LatticeScene scene(spec);
  for (const auto& t : spec.tanks) scene.add_tank(t);
  for (const auto& s : spec.solid_boxes) scene.add_solid(s);
  for (const auto& f : spec.fluid_boxes) scene.add_fluid(f);
  return scene.particles();
}

}  // namespace mps
