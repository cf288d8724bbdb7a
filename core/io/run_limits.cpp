#include "io/run_limits.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace mps {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Lattice indices are longs: points farther than this many l0 from the origin would overflow them.
constexpr double kMaxLatticeIndex = 1e12;
// Bytes a particle costs besides its neighbour pairs: its arrays (74), the step's scratch
// (start positions, accelerations, lambda: 56), the search's cell lists (20), the pressure
// unknowns (24), and the lattice map it is built in (about 120 a point, freed after the build).
constexpr double kBytesPerParticle = 300.0;
// Bytes per neighbour pair: index and distance (12), and a matrix entry where the pair is
// within the Laplacian radius (12), counted for every pair as an upper bound.
constexpr double kBytesPerPair = 24.0;

double volume(const Vec3& lo, const Vec3& hi, int dimension) {
  double v = 1.0;
  for (int a = 0; a < dimension; ++a) v *= std::max(0.0, hi[a] - lo[a]);
  return v;
}

struct Accumulator {
  const CaseSpec& spec;
  double lattice_volume = 0.0;  // in m^d, over l0^d at the end
  Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);

  void check_place(const Vec3& x, const std::string& where) const {
    for (int a = 0; a < spec.dimension; ++a) {
      if (!(std::abs(x[a]) / spec.l0 <= kMaxLatticeIndex)) {
        std::ostringstream why;
        why << where << ": " << x[a] << " m lies more than 1e12 l0 from the origin (out of range for l0 = "
            << spec.l0 << " m)";
        throw InputError(why.str());
      }
    }
  }
  // A box with `layers` lattice layers around it; `hollow`: only the layers count (a tank).
  void add(const Vec3& min, const Vec3& max, int layers, bool hollow, const std::string& where) {
    check_place(min, where + ".min");
    check_place(max, where + ".max");
    const Vec3 grow = Vec3::Constant(layers * spec.l0);
    const Vec3 outer_min = min - grow, outer_max = max + grow;
    lattice_volume += volume(outer_min, outer_max, spec.dimension) - (hollow ? volume(min, max, spec.dimension) : 0.0);
    lo = lo.cwiseMin(outer_min);
    hi = hi.cwiseMax(outer_max);
  }
};

std::string indexed(const std::string& list, std::size_t i) { return list + "." + std::to_string(i); }

}  // namespace

double default_memory_limit_mb() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return 16384.0;  // unknown: assume a 16 GiB machine
  return 0.8 * static_cast<double>(pages) * static_cast<double>(page_size) / (1024.0 * 1024.0);
}

RunEstimate estimate_run(const CaseSpec& spec, const std::string& source, const std::vector<Bounds>& shapes) {
  if (!(spec.l0 > 0.0)) {  // the estimate counts lattice points of spacing l0
    std::ostringstream what;
    what << source << ": l0 " << spec.l0 << ": the particle spacing must be positive";
    throw InputError(what.str());
  }
  const int d = spec.dimension;
  Accumulator all{spec};
  for (std::size_t i = 0; i < spec.tanks.size(); ++i) {
    const auto& t = spec.tanks[i];
    all.add(t.min, t.max, t.wall_layers + t.dummy_layers, true, indexed(source + ": geometry.tanks", i));
  }
  for (std::size_t i = 0; i < spec.solid_boxes.size(); ++i) {
    const auto& s = spec.solid_boxes[i];
    all.add(s.min, s.max, 0, false, indexed(source + ": geometry.solid_boxes", i));
  }
  for (std::size_t i = 0; i < spec.fluid_boxes.size(); ++i) {
    all.add(spec.fluid_boxes[i].min, spec.fluid_boxes[i].max, 0, false, indexed(source + ": geometry.fluid_boxes", i));
  }
  for (const auto& b : shapes) all.add(b.min, b.max, 8, false, b.where);  // 8: the most layers a solid has

  RunEstimate e;
  e.particles = all.lattice_volume / std::pow(spec.l0, d);
  const auto& radii = spec.solver.radii;
  const double re = std::max({radii.number_density, radii.gradient, radii.laplacian});  // in l0
  const double pairs = d == 2 ? kPi * re * re : 4.0 / 3.0 * kPi * re * re * re;
  // The search grid spans the domain: the case's, or the scene with room above (simulation.cpp).
  Vec3 lo = all.lo, hi = all.hi;
  if (spec.has_domain) {
    all.check_place(spec.domain_min, source + ": geometry.domain.min");
    all.check_place(spec.domain_max, source + ": geometry.domain.max");
    lo = spec.domain_min;
    hi = spec.domain_max;
  } else if (e.particles > 0.0) {
    hi[d - 1] += hi[d - 1] - lo[d - 1];
  }
  e.cells = e.particles > 0.0 ? 1.0 : 0.0;
  for (int a = 0; a < d && e.particles > 0.0; ++a) e.cells *= std::max(1.0, (hi[a] - lo[a]) / (re * spec.l0) + 4.0);
  e.memory_mb = (e.particles * (kBytesPerParticle + kBytesPerPair * pairs) + 8.0 * e.cells) / (1024.0 * 1024.0);
  return e;
}

void check_run_limits(const CaseSpec& spec, const std::string& source, const std::vector<Bounds>& shapes) {
  const RunEstimate e = estimate_run(spec, source, shapes);
  const double memory_limit = spec.limits.max_memory_mb > 0.0 ? spec.limits.max_memory_mb : default_memory_limit_mb();
  std::ostringstream why;
  why.precision(3);
  if (!(e.particles <= spec.limits.max_particles)) {
    why << source << ": limits.max_particles: the case would build about " << e.particles
        << " particles, more than the limit of " << spec.limits.max_particles
        << " (raise limits.max_particles, or a larger l0)";
    throw InputError(why.str());
  }
  if (!(e.memory_mb <= memory_limit)) {
    why << source << ": limits.max_memory_mb: the case would need about " << e.memory_mb << " MB ("
        << e.particles << " particles, " << e.cells << " search cells), more than the limit of " << memory_limit
        << " MB (raise limits.max_memory_mb, or a larger l0 or smaller geometry.domain)";
    throw InputError(why.str());
  }
  // The fewest steps the run can take: an adaptive dt never grows past max_dt.
  const double dt = spec.time.adaptive && spec.time.max_dt > 0.0 ? spec.time.max_dt : spec.time.dt;
  const double steps = spec.time.end / dt;
  if (!(steps <= spec.limits.max_steps)) {
    why << source << ": limits.max_steps: the case would take " << (spec.time.adaptive ? "at least " : "about ")
        << steps << " steps (time.end / " << (spec.time.adaptive ? "time.adaptive.max_dt" : "time.dt")
        << "), more than the limit of " << spec.limits.max_steps
        << " (raise limits.max_steps, or a larger dt or smaller time.end)";
    throw InputError(why.str());
  }
}

}  // namespace mps
