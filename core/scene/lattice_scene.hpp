// The one particle lattice of a case (points at (i + 1/2) l0, z = 0 in 2D) and
// the scene collected on it: every shape, from a box of the case or a mesh of
// geometry/, puts its particles here, so boxes and meshes mix in one case.
// Where shapes overlap, wall beats dummy beats fluid.
#pragma once
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "model/case_spec.hpp"

namespace mps {

using LatticeIndex = std::array<long, 3>;

struct Lattice {
  double l0;
  int dimension;
  Vec3 point(const LatticeIndex& k) const;
  LatticeIndex index_of(const Vec3& x) const;  // of the lattice point nearest x
  // Visits every lattice point of the box [lo, hi] (z = 0 in 2D), with a margin of one point.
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

// The layer a depth below a solid's surface falls in: wall layers first, then
// dummy layers; false beyond them.
bool layer_type(double depth, double l0, int wall_layers, int dummy_layers, ParticleType& type);

class LatticeScene {
 public:
  explicit LatticeScene(const CaseSpec& spec);

  const Lattice& lattice() const { return lattice_; }
  void add_tank(const TankSpec& tank);
  void add_solid(const SolidBoxSpec& box);
  // Returns how many lattice points of the box were left out as solid (a solid's or a tank's walls).
  std::size_t add_fluid(const FluidBoxSpec& box);

  // For shapes built elsewhere (geometry/): a wall or dummy point, a point no
  // fluid may take (inside a solid or too near its surface), a fluid point.
  bool put(const LatticeIndex& k, ParticleType type);
  void forbid_fluid(const LatticeIndex& k) { solid_.insert(k); }
  bool fluid_forbidden(const LatticeIndex& k) const { return solid_.count(k) != 0; }
  bool put_fluid(const LatticeIndex& k, const Vec3& velocity);

  Particles particles() const;

 private:
  const CaseSpec& spec_;
  Lattice lattice_;
  // Ordered by (x, y, z) lattice index: neighbours in space end up near in memory.
  std::map<LatticeIndex, ParticleType> type_;
  std::map<LatticeIndex, Vec3> velocity_;
  std::set<LatticeIndex> solid_;
};

}  // namespace mps
