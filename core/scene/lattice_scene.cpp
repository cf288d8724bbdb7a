#include "scene/lattice_scene.hpp"

#include <algorithm>
#include <limits>

namespace mps {

Vec3 Lattice::point(const LatticeIndex& k) const {
  Vec3 x = Vec3::Zero();
  for (int a = 0; a < dimension; ++a) x[a] = (static_cast<double>(k[a]) + 0.5) * l0;
  return x;
}

LatticeIndex Lattice::index_of(const Vec3& x) const {
  LatticeIndex k{0, 0, 0};
  for (int a = 0; a < dimension; ++a) k[a] = std::lround(x[a] / l0 - 0.5);
  return k;
}

bool layer_type(double depth, double l0, int wall_layers, int dummy_layers, ParticleType& type) {
  const double layer = std::floor(depth / l0 + 1e-9);
  if (layer < wall_layers) {
    type = ParticleType::wall;
    return true;
  }
  if (layer < wall_layers + dummy_layers) {
    type = ParticleType::dummy;
    return true;
  }
  return false;
}

namespace {
int priority(ParticleType t) { return t == ParticleType::wall ? 3 : t == ParticleType::dummy ? 2 : 1; }
}  // namespace

LatticeScene::LatticeScene(const CaseSpec& spec) : spec_(spec), lattice_{spec.l0, spec.dimension} {}

void LatticeScene::add_tank(const TankSpec& tank) {
  const int top = spec_.dimension - 1;  // the vertical axis: y in 2D, z in 3D
  const double thickness = (tank.wall_layers + tank.dummy_layers) * spec_.l0;
  Vec3 lo = tank.min, hi = tank.max;
  for (int a = 0; a < spec_.dimension; ++a) {
    lo[a] -= thickness;
    hi[a] += (a == top && tank.open_top) ? 0.0 : thickness;
  }
  lattice_.for_each_in(lo, hi, [&](const LatticeIndex& k) {
    const Vec3 x = lattice_.point(k);
    double depth = 0.0;
    for (int a = 0; a < spec_.dimension; ++a) {
      if (x[a] < lo[a] || x[a] > hi[a]) return;
      depth = std::max({depth, tank.min[a] - x[a], x[a] - tank.max[a]});
    }
    ParticleType type;
    if (depth > 0.0 && layer_type(depth, spec_.l0, tank.wall_layers, tank.dummy_layers, type)) {
      put(k, type);
      forbid_fluid(k);  // a fluid box that reaches into the walls is told so (add_fluid's count)
    }
  });
}

void LatticeScene::add_solid(const SolidBoxSpec& box) {
  lattice_.for_each_in(box.min, box.max, [&](const LatticeIndex& k) {
    const Vec3 x = lattice_.point(k);
    double depth = std::numeric_limits<double>::max();
    for (int a = 0; a < spec_.dimension; ++a) depth = std::min({depth, x[a] - box.min[a], box.max[a] - x[a]});
    ParticleType type;
    if (depth > 0.0 && layer_type(depth, spec_.l0, box.wall_layers, box.dummy_layers, type)) put(k, type);
    if (depth > 0.0) solid_.insert(k);
  });
}

std::size_t LatticeScene::add_fluid(const FluidBoxSpec& box) {
  std::size_t left_out = 0;
  lattice_.for_each_in(box.min, box.max, [&](const LatticeIndex& k) {
    const Vec3 x = lattice_.point(k);
    for (int a = 0; a < spec_.dimension; ++a) {
      if (!(x[a] > box.min[a] && x[a] < box.max[a])) return;
    }
    if (fluid_forbidden(k)) {
      ++left_out;
      return;
    }
    put_fluid(k, box.velocity);
  });
  return left_out;
}

bool LatticeScene::put(const LatticeIndex& k, ParticleType type) {
  auto it = type_.find(k);
  if (it == type_.end()) {
    type_.emplace(k, type);
    return true;
  }
  if (priority(type) > priority(it->second)) it->second = type;
  return it->second == type;
}

bool LatticeScene::put_fluid(const LatticeIndex& k, const Vec3& velocity) {
  if (!put(k, ParticleType::fluid)) return false;
  velocity_[k] = velocity;
  return true;
}

Particles LatticeScene::particles() const {
  Particles p;
  p.dimension = spec_.dimension;
  for (const auto& [k, type] : type_) {
    const auto v = velocity_.find(k);
    p.add(lattice_.point(k), (type == ParticleType::fluid && v != velocity_.end()) ? v->second : Vec3::Zero(),
          type);
  }
  return p;
}

}  // namespace mps
