#include "particle_layers.hpp"

#include <vector>

namespace mps::geometry {

namespace {

// Lattice points of the shape's box widened by margin, each probed against the
// surface (in parallel: CGAL's queries are read-only once the tree is built).
struct ProbedPoints {
  std::vector<LatticeIndex> index;
  std::vector<SurfaceProbe> probe;
};

ProbedPoints probe_lattice(const Lattice& lattice, const SolidShape& shape, double margin) {
  ProbedPoints out;
  const Vec3 pad = Vec3::Constant(margin);
  lattice.for_each_in(shape.box_min() - pad, shape.box_max() + pad,
                      [&](const LatticeIndex& k) { out.index.push_back(k); });
  out.probe.resize(out.index.size());
  const long n = static_cast<long>(out.index.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < n; ++i) out.probe[i] = shape.probe(lattice.point(out.index[i]));
  return out;
}

}  // namespace

void add_solid_layers(LatticeScene& scene, const SolidShape& solid, int wall_layers, int dummy_layers,
                      NormalMap& normals) {
  const Lattice& lattice = scene.lattice();
  const double clearance = 0.5 * lattice.l0 * (1.0 - 1e-6);  // l0/2, with room for rounding
  const ProbedPoints points = probe_lattice(lattice, solid, lattice.l0);
  for (std::size_t i = 0; i < points.index.size(); ++i) {
    const LatticeIndex& k = points.index[i];
    const SurfaceProbe& p = points.probe[i];
    if (!p.inside) {
      if (p.distance < clearance) scene.forbid_fluid(k);
      continue;
    }
    scene.forbid_fluid(k);
    ParticleType type;
    if (p.distance > 0.0 && layer_type(p.distance, lattice.l0, wall_layers, dummy_layers, type) &&
        scene.put(k, type)) {
      normals[k] = p.normal;
    }
  }
}

std::size_t add_fluid_fill(LatticeScene& scene, const SolidShape& region, const Vec3& velocity) {
  const ProbedPoints points = probe_lattice(scene.lattice(), region, 0.0);
  std::size_t left_out = 0;
  for (std::size_t i = 0; i < points.index.size(); ++i) {
    if (!points.probe[i].inside) continue;
    if (scene.fluid_forbidden(points.index[i])) {
      ++left_out;
      continue;
    }
    scene.put_fluid(points.index[i], velocity);
  }
  return left_out;
}

}  // namespace mps::geometry
