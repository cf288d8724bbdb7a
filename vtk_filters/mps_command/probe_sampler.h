// When `mps run` reads the probes: at step 0, then every time.probe_interval (every step
// when 0). Its position (the next step due, the samples taken) goes into checkpoints, so a
// resumed run samples at the same steps as the uninterrupted one.
#pragma once
#include "mpsRunOutput.h"
#include "stepping/simulation.hpp"

class ProbeSampler {
 public:
  struct Position {
    long next_step = 0;
    long samples = 0;
  };

  ProbeSampler(const mps::Simulation& simulation, mpsRunOutput& output, Position start)
      : sim_(simulation), output_(output), position_(start) {}
  void sample_if_due();
  Position position() const { return position_; }

 private:
  const mps::Simulation& sim_;
  mpsRunOutput& output_;
  Position position_;
};
