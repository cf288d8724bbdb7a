// The mps command's checkpoints (DESIGN.md: mps run --resume DIR). DIR/checkpoint.bin holds
// the solver's state (core/io/checkpoint.hpp) and this front end's record of the run: the case
// file it was started from (mesh paths are relative to it), the run folder's position, the
// probe sampler's, and the wall time spent so far.
#pragma once
#include <chrono>
#include <string>

#include "mpsRunOutput.h"
#include "probe_sampler.h"
#include "stepping/simulation.hpp"

struct RunRecord {
  std::string case_path;
  mpsRunOutput::Position output;
  ProbeSampler::Position sampler;
  double wall_time_s = 0.0;
  double output_s = 0.0;
  int threads = 0;  // bit-for-bit repetition needs the same count
};

struct ResumePoint {
  mps::SimulationState state;
  RunRecord record;
};

std::string checkpoint_path(const std::string& folder);
// InputError naming the file when there is none or it is damaged.
ResumePoint read_resume_point(const std::string& folder);
// std::runtime_error when it cannot be written; the previous checkpoint is then kept.
void write_run_checkpoint(const std::string& folder, const mps::Simulation& simulation, const RunRecord& record);

// Every checkpoint.every_steps steps and every checkpoint.every_minutes of wall time
// (each rule off when 0), counted from the last checkpoint or the start.
class CheckpointSchedule {
 public:
  CheckpointSchedule(const mps::CheckpointSpec& spec, long start_step);
  bool due(long step) const;
  void written(long step);

 private:
  mps::CheckpointSpec spec_;
  long last_step_;
  std::chrono::steady_clock::time_point last_time_;
};
