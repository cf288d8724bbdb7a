#include "scene_builder.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace mps {

namespace {

using LatticeIndex = std::array<long, 3>;

struct Lattice {
  double l0;
  int dimension;
  Vec3 point(const LatticeIndex& k) const {
    Vec3 x = Vec3::Zero();
    for (int a = 0; a < dimension; ++a) x[a] = (static_cast<double>(k[a]) + 0.5) * l0;
    return x;
  }
  // Visits every lattice point of the box [lo, hi] (z = 0 in 2D).
  template <typename Visit>
  void for_each_in(const Vec3& lo, const Vec3& hi, Visit visit) const {
    long first[3] = {0, 0, 0};
    long last[3] = {0, 0, 0};
    for (int a = 0; a < dimension; ++a) {
      first[a] = static_cast<long>(std::floor(lo[a] / l0 - 0.5)) - 1;
      last[a] = static_cast<long>(std::ceil(hi[a] / l0 - 0.5)) + 1;
    }
    for (long k = first[2]; k <= last[2]; ++k)
      for (long j = first[1]; j <= last[1]; ++j)
        for (long i = first[0]; i <= last[0]; ++i) visit(LatticeIndex{i, j, k});
  }
};

// The layer a depth falls in: wall layers first, then dummy layers, else none.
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

int priority(ParticleType t) { return t == ParticleType::wall ? 3 : t == ParticleType::dummy ? 2 : 1; }

class SceneCollector {
 public:
  explicit SceneCollector(const CaseSpec& spec) : spec_(spec), lattice_{spec.l0, spec.dimension} {}

  void add_tank(const TankSpec& tank) {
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
      if (depth > 0.0 && layer_type(depth, spec_.l0, tank.wall_layers, tank.dummy_layers, type)) put(k, type);
    });
  }

  void add_solid(const SolidBoxSpec& box) {
    lattice_.for_each_in(box.min, box.max, [&](const LatticeIndex& k) {
      const Vec3 x = lattice_.point(k);
      double depth = std::numeric_limits<double>::max();
      for (int a = 0; a < spec_.dimension; ++a) depth = std::min({depth, x[a] - box.min[a], box.max[a] - x[a]});
      ParticleType type;
      if (depth > 0.0 && layer_type(depth, spec_.l0, box.wall_layers, box.dummy_layers, type)) put(k, type);
      if (depth > 0.0) solid_.insert(k);
    });
  }

  void add_fluid(const FluidBoxSpec& box) {
    lattice_.for_each_in(box.min, box.max, [&](const LatticeIndex& k) {
      const Vec3 x = lattice_.point(k);
      for (int a = 0; a < spec_.dimension; ++a) {
        if (!(x[a] > box.min[a] && x[a] < box.max[a])) return;
      }
      if (solid_.count(k)) return;
      if (put(k, ParticleType::fluid)) velocity_[k] = box.velocity;
    });
  }

  Particles particles() const {
    Particles p;
    p.dimension = spec_.dimension;
    for (const auto& [k, type] : type_) {
      const auto v = velocity_.find(k);
      p.add(lattice_.point(k), (type == ParticleType::fluid && v != velocity_.end()) ? v->second : Vec3::Zero(),
            type);
    }
    return p;
  }

 private:
  bool put(const LatticeIndex& k, ParticleType type) {
    auto it = type_.find(k);
    if (it == type_.end()) {
      type_.emplace(k, type);
      return true;
    }
    if (priority(type) > priority(it->second)) it->second = type;
    return it->second == type;
  }

  const CaseSpec& spec_;
  Lattice lattice_;
  // Ordered by (x, y, z) lattice index: neighbours in space end up near in memory.
  std::map<LatticeIndex, ParticleType> type_;
  std::map<LatticeIndex, Vec3> velocity_;
  std::set<LatticeIndex> solid_;
};

}  // namespace

Particles build_particles(const CaseSpec& spec) {
  SceneCollector scene(spec);
  for (const auto& t : spec.tanks) scene.add_tank(t);
  for (const auto& s : spec.solid_boxes) scene.add_solid(s);
  for (const auto& f : spec.fluid_boxes) scene.add_fluid(f);
  return scene.particles();
}

}  // namespace mps
