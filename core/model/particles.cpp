#include "model/particles.hpp"

#include <algorithm>
#include <numeric>

namespace mps {

const char* particle_type_name(ParticleType type) {
  switch (type) {
    case ParticleType::fluid: return "fluid";
    case ParticleType::wall: return "wall";
    case ParticleType::dummy: return "dummy";
    case ParticleType::lost: return "lost";
  }
  return "unknown";
}

void Particles::add(const Vec3& x, const Vec3& u, ParticleType t) {
  position.push_back(x);
  velocity.push_back(u);
  pressure.push_back(0.0);
  number_density.push_back(0.0);
  type.push_back(t);
  free_surface.push_back(0);
  id.push_back(static_cast<std::int32_t>(id.size()));
}

void Particles::number_in_scene_order() {
  id.resize(size());
  std::iota(id.begin(), id.end(), 0);
}

void Particles::shrink_to_fit() {
  position.shrink_to_fit();
  velocity.shrink_to_fit();
  pressure.shrink_to_fit();
  number_density.shrink_to_fit();
  type.shrink_to_fit();
  free_surface.shrink_to_fit();
  id.shrink_to_fit();
}

std::size_t Particles::count(ParticleType t) const {
  return static_cast<std::size_t>(std::count(type.begin(), type.end(), t));
}

}  // namespace mps
