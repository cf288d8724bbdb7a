// Wall-pressure probes. A probe reads the pressure of the wall particle nearest
// its point (the review's reading of P); with a sensor radius it also gives the
// mean over the wall particles within that radius of the point (a sensor face).
// Walls do not move, so the particles are chosen once.
#pragma once
#include <string>
#include <vector>

#include "case_spec.hpp"

namespace mps {


class ProbeSet {
 public:
  ProbeSet(const std::vector<ProbeSpec>& specs, const Particles& particles);
  // Column names of probes.csv: each probe's name, and name_sensor for those with a radius.
  std::vector<std::string> columns() const;
  std::vector<double> read(const Particles& particles) const;
  std::size_t size() const { return probes_.size(); }

 private:
  struct Probe {
    std::string name;
    std::size_t nearest;
    std::vector<std::size_t> sensor;
  };
  std::vector<Probe> probes_;
};

}  // namespace mps
