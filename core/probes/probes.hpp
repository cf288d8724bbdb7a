// The probes of a run (ProbeSpec::kind). A water_height probe reads water_height() at its point
// (water_height.hpp), from the fluid as it is. Wall-pressure probes: a probe reads the pressure of the wall particle nearest
// its point (the review's reading of P). With a sensor radius it also gives what
// a flush-mounted sensor face sees: the face (a segment in 2D, a disc in 3D,
// centred on the point, normal to the wall's normal) is sampled evenly and each
// sample takes the pressure of its nearest wall particle, so each particle counts
// with the share of the face it covers. Walls do not move: particles are chosen once, by their
// index in the scene as built (Particles::id), and found again when the particles are reordered.
#pragma once
#include <string>
#include <vector>

#include "model/case_spec.hpp"

namespace mps {

class ProbeSet {
 public:
  // InputError for a wall_pressure probe farther than its sensor radius plus `reach` from every wall particle: it
  // would read a wall it does not lie on. A run's reach is a lattice cell's diagonal, sqrt(d) l0: a
  // wall's first layer lies up to one l0 behind its surface (a tank side on a lattice point leaves
  // that point empty) and up to l0/2 to the side of a point on it, so a probe on the wall can be
  // sqrt(1 + (d - 1)/4) l0 from the nearest wall particle (1.12 l0 on case_small's side at l0 0.04).
  ProbeSet(const std::vector<ProbeSpec>& specs, const Particles& particles, double reach);
  // Column names of probes.csv: each probe's name, and name_sensor for wall_pressure probes with a
  // radius.
  std::vector<std::string> columns() const;
  // The probes' values; `particles` in the order of the last follow() (of the constructor's).
  std::vector<double> read(const Particles& particles) const;
  std::size_t size() const { return probes_.size(); }
  // The particles were reordered (or restored in another order): find the probes' particles again
  // by their ids.
  void follow(const Particles& particles);

 private:
  struct Probe {
    ProbeSpec spec;
    std::size_t nearest;  // wall_pressure
    std::vector<std::size_t> face_samples;  // the nearest wall particle of each face sample
  };
  // In the scene's order (the constructor's particles, id = index), and in the current order.
  std::vector<Probe> scene_probes_;
  std::vector<Probe> probes_;
};

}  // namespace mps
