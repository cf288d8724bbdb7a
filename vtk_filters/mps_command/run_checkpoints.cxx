#include "run_checkpoints.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/checkpoint.hpp"
#include "model/errors.hpp"

namespace {

nlohmann::json encode(const RunRecord& r) {
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& [time, file] : r.output.frames) frames.push_back({time, file});
  return {{"case_path", r.case_path},
          {"frames", frames},
          {"probe_bytes", r.output.probe_bytes},
          {"probe_next_step", r.sampler.next_step},
          {"probe_samples", r.sampler.samples},
          {"wall_time_s", r.wall_time_s},
          {"output_s", r.output_s},
          {"threads", r.threads}};
}

RunRecord decode(const std::string& text, const std::string& where) {
  try {
    const auto j = nlohmann::json::parse(text);
    RunRecord r;
    r.case_path = j.at("case_path").get<std::string>();
    for (const auto& f : j.at("frames")) r.output.frames.emplace_back(f.at(0).get<double>(), f.at(1).get<std::string>());
    r.output.probe_bytes = j.at("probe_bytes").get<std::uint64_t>();
    r.sampler.next_step = j.at("probe_next_step").get<long>();
    r.sampler.samples = j.at("probe_samples").get<long>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.output_s = j.at("output_s").get<double>();
    r.threads = j.at("threads").get<int>();
    for (const auto& [time, file] : r.output.frames) {
      if (file.find('/') != std::string::npos || file.rfind("particles_", 0) != 0) {
        throw mps::InputError(where + ": the run record names a frame '" + file + "' outside the run folder");
      }
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw mps::InputError(where + ": the run record is damaged (" + std::string(e.what()).substr(0, 120) + ")");
  }
}

}  // namespace

std::string checkpoint_path(const std::string& folder) {
  return (std::filesystem::path(folder) / "checkpoint.bin").string();
}

ResumePoint read_resume_point(const std::string& folder) {
  const std::string path = checkpoint_path(folder);
  if (!std::filesystem::exists(path)) {
    throw mps::InputError(path + ": no checkpoint to resume from (the run completed, or stopped before its first one)");
  }
  mps::Checkpoint checkpoint = mps::read_checkpoint(path);
  return {std::move(checkpoint.simulation), decode(checkpoint.front_end, path)};
}

void write_run_checkpoint(const std::string& folder, const mps::Simulation& simulation, const RunRecord& record) {
  mps::write_checkpoint(checkpoint_path(folder), {simulation.state(), encode(record).dump()});
}

CheckpointSchedule::CheckpointSchedule(const mps::CheckpointSpec& spec, long start_step)
    : spec_(spec), last_step_(start_step), last_time_(std::chrono::steady_clock::now()) {}

bool CheckpointSchedule::due(long step) const {
  if (spec_.every_steps > 0 && step - last_step_ >= spec_.every_steps) return true;
  if (spec_.every_minutes <= 0.0) return false;
  const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_time_).count() / 60.0;
  return minutes >= spec_.every_minutes;
}

void CheckpointSchedule::written(long step) {
  last_step_ = step;
  last_time_ = std::chrono::steady_clock::now();
}
