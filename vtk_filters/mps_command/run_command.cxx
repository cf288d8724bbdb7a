// mps run: read and check the case (nothing is written before it passed), then
// step the simulation, writing frames at the output times and probes as asked,
// and checkpoints as the case asks and when SIGINT / SIGTERM ask it to stop.
// mps run --resume DIR continues such a run from its last checkpoint.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "commands.h"
#include "io/case_reader.hpp"
#include "malloc_policy.h"
#include "model/errors.hpp"
#include "mpsCaseLoader.h"
#include "mpsRunOutput.h"
#include "probe_sampler.h"
#include "progress_line.h"
#include "run_checkpoints.h"
#include "run_summary.h"
#include "stepping/simulation.hpp"
#include "stop_signal.h"

namespace {

struct RunArguments {
  mps::CaseRequest request;
  std::string out;
  std::string resume;  // the run folder to continue
  bool quiet = false;
};

RunArguments parse_arguments(const std::vector<std::string>& args) {
  RunArguments a;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const auto value = [&]() -> const std::string& {
      if (k + 1 >= args.size()) throw mps::InputError("mps run: " + arg + " needs a value");
      return args[++k];
    };
    if (arg == "--out") {
      a.out = value();
    } else if (arg == "--preset") {
      a.request.preset = value();
    } else if (arg == "--set") {
      a.request.overrides.push_back(value());
    } else if (arg == "--quiet") {
      a.quiet = true;
    } else if (arg == "--resume") {
      a.resume = value();
    } else if (!arg.empty() && arg[0] == '-') {
      throw mps::InputError("mps run: unknown option '" + arg +
                            "' (valid: --out, --preset, --set, --quiet, --resume)");
    } else if (a.request.path.empty()) {
      a.request.path = arg;
    } else {
      throw mps::InputError("mps run: a second case file '" + arg + "' (give one case)");
    }
  }
  if (!a.resume.empty()) {
    // The folder's case.json is the case as run: a change to it would break the repetition.
    if (!a.request.path.empty() || !a.request.preset.empty() || !a.request.overrides.empty() || !a.out.empty()) {
      throw mps::InputError("mps run --resume DIR: takes the run folder only (no case, --out, --preset or --set)");
    }
    return a;
  }
  if (a.request.path.empty()) throw mps::InputError("mps run: no case file given (mps run CASE.json)");
  return a;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string minutes_text(double seconds) {
  std::ostringstream text;
  text << seconds / 60.0;
  return text.str();
}

// Thrown from the step callback once the checkpoint asked by a signal, or by the wall-time
// limit, is written: `reason` and the exit code (128 + the signal; 75, EX_TEMPFAIL, for the
// limit: the run is to be resumed, not mended).
struct RunPaused {
  std::string reason;
  int code;
};
constexpr int kExitWallTimeLimit = 75;

}  // namespace

int mps_run(const std::vector<std::string>& args) {
  RunArguments arguments;
  std::unique_ptr<mps::Simulation> simulation;
  nlohmann::json resolved;
  std::optional<ResumePoint> resume;
  std::string case_path;
  try {
    arguments = parse_arguments(args);
    if (!arguments.resume.empty()) {
      resume = read_resume_point(arguments.resume);
      arguments.out = arguments.resume;
      case_path = resume->record.case_path;
      resolved = mps::load_case_json(arguments.resume + "/case.json");
    } else {
      case_path = arguments.request.path;
      resolved = mps::resolve_case_json(arguments.request);
    }
    const mps::CaseSpec spec = mps::parse_case(resolved, case_path);
    // The one way a case is built (shared with vtkMPSSimulation); warnings go to stderr.
    std::vector<std::string> warnings;
    simulation = mpsBuildSimulation(spec, case_path, warnings);
    for (const auto& w : warnings) std::cerr << "mps: warning: " << w << "\n";
    for (const auto& w : simulation->warnings()) std::cerr << "mps: warning: " << w << "\n";  // time-step bounds
    if (resume) simulation->restore(resume->state);
  } catch (const mps::InputError& e) {
    std::cerr << "mps: " << e.what() << "\n";
    return 2;
  }
  mps::Simulation& sim = *simulation;
  keep_step_arrays_on_the_heap(sim.particles().size());  // malloc_policy.h
  if (arguments.out.empty()) {
    arguments.out = "out/" + sim.spec().name + (arguments.request.preset.empty() ? "" : "-" + arguments.request.preset);
  }
  const int threads = omp_get_max_threads();
  if (resume && resume->record.threads != threads) {
    std::cerr << "mps: warning: the run used " << resume->record.threads << " threads, this one " << threads
              << ": the results will not repeat the uninterrupted run bit for bit\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const double wall_before = resume ? resume->record.wall_time_s : 0.0;
  double output_s = resume ? resume->record.output_s : 0.0;
  std::string status = "completed";
  int code = 0;
  try {
    std::unique_ptr<mpsRunOutput> output;
    if (resume) {
      output = std::make_unique<mpsRunOutput>(arguments.out, resume->record.output);
    } else {
      output = std::make_unique<mpsRunOutput>(arguments.out, sim.probes().columns());
      output->WriteText("case.json", resolved.dump(2) + "\n");
      std::remove(checkpoint_path(arguments.out).c_str());  // an earlier run's, not this one's
    }
    output->SetFields(sim.spec().output.fields);
    ProbeSampler probes(sim, *output, resume ? resume->record.sampler : ProbeSampler::Position{});
    CheckpointSchedule schedule(sim.spec().checkpoint, sim.steps());
    const auto checkpoint = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      write_run_checkpoint(arguments.out, sim,
                           {case_path, output->CurrentPosition(), probes.position(),
                            wall_before + seconds_since(start), output_s, threads});
      schedule.written(sim.steps());
      output_s += seconds_since(t0);
    };
    install_stop_signal_handlers();
    ProgressLine progress(!arguments.quiet);
    const double end = sim.spec().time.end;
    // Counted for this invocation alone: each --resume gets the case's time slot afresh.
    const double wall_limit_s = 60.0 * sim.spec().limits.max_wall_minutes;
    const std::vector<double> times = sim.output_times();
    try {
      for (std::size_t k = output->FrameCount(); k < times.size(); ++k) {
        const double t = times[k];
        sim.advance_to(t, [&] {
          const auto t0 = std::chrono::steady_clock::now();
          probes.sample_if_due();
          output_s += seconds_since(t0);
          const auto& st = sim.statistics();
          progress.update(sim.time(), end, st.steps, st.courant, st.solver_iterations_last);
          if (const int signal_number = stop_signal_received()) {
            checkpoint();
            throw RunPaused{std::string("interrupted by ") + stop_signal_name(signal_number), 128 + signal_number};
          }
          if (wall_limit_s > 0.0 && seconds_since(start) >= wall_limit_s) {
            checkpoint();
            throw RunPaused{"paused by limits.max_wall_minutes (" + minutes_text(wall_limit_s) + " min)",
                            kExitWallTimeLimit};
          }
          if (schedule.due(st.steps)) checkpoint();
        });
        const auto t0 = std::chrono::steady_clock::now();
        if (sim.steps() == 0) probes.sample_if_due();
        output->WriteFrame(sim.particles(), sim.time());  // t is where the state is (output_times)
        output_s += seconds_since(t0);
      }
    } catch (const mps::SimulationFailure& e) {
      status = std::string("stopped: ") + e.what();
      code = 1;
    } catch (const RunPaused& pause) {
      status = pause.reason + " at step " + std::to_string(sim.steps()) + "; checkpoint written (mps run --resume " +
               arguments.out + ")";
      code = pause.code;
    }
    progress.finish();
    output->WriteText("summary.json",
                      run_summary(sim, status, wall_before + seconds_since(start), output_s).dump(2) + "\n");
    if (code == 0) std::remove(checkpoint_path(arguments.out).c_str());  // nothing is left to resume
  } catch (const std::runtime_error& e) {
    const bool kept = std::ifstream(checkpoint_path(arguments.out)).good();
    std::cerr << "mps: " << e.what()
              << (kept ? "; the last checkpoint is kept (mps run --resume " + arguments.out + ")" : std::string())
              << "\n";
    return 1;
  }
  if (code > 128 || code == kExitWallTimeLimit) {
    std::cerr << "mps: " << status << "\n";
  } else if (code != 0) {
    std::cerr << "mps: " << status << " (the last good frame is kept in " << arguments.out << ")\n";
  } else if (!arguments.quiet) {
    std::cerr << "mps: completed " << sim.steps() << " steps; results in " << arguments.out << "\n";
  }
  // Said even with --quiet: the results rest on pressures that missed their tolerance.
  if (const std::string solves = sim.unconverged_solves_warning(); !solves.empty()) {
    std::cerr << "mps: warning: " << solves << "\n";
  }
  if (const std::string collisions = sim.unsettled_collisions_warning(); !collisions.empty()) {
    std::cerr << "mps: warning: " << collisions << "\n";
  }
  return code;
}
