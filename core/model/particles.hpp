// Particles as a structure of arrays. 2D cases keep z = 0: the dimension is a
// property of the case (Particles::dimension), not a copy of the code.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mps {

using Vec3 = Eigen::Vector3d;

// Wall particles are pressure unknowns and keep the fluid out; dummy particles
// only complete the number density near walls (EQUATIONS.md section C).
enum class ParticleType : std::uint8_t { fluid = 0, wall = 1, dummy = 2, lost = 3 };

const char* particle_type_name(ParticleType type);

struct Particles {
  int dimension = 2;
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<double> pressure;
  std::vector<double> number_density;
  std::vector<ParticleType> type;
  std::vector<std::uint8_t> free_surface;  // 1 where the free-surface rule set p = 0
  // The particle's index in the scene as built (add() numbers them; the Simulation reorders the
  // particles by cell now and then, cell_order.hpp); frames are written in id order.
  std::vector<std::int32_t> id;

  std::size_t size() const { return position.size(); }
  // id = 0, 1, ...: the order as it stands is the scene's.
  void number_in_scene_order();
  void add(const Vec3& x, const Vec3& u, ParticleType t);
  // Drops the spare capacity that adding one particle at a time leaves (up to as much again).
  void shrink_to_fit();
  std::size_t count(ParticleType t) const;
  bool is_fluid(std::size_t i) const { return type[i] == ParticleType::fluid; }
  // Particles that carry pressure: fluid and wall (dummies and lost ones do not).
  bool carries_pressure(std::size_t i) const {
    return type[i] == ParticleType::fluid || type[i] == ParticleType::wall;
  }
};

}  // namespace mps
