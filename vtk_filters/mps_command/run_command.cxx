// mps run: read and check the case (nothing is written before it passed), then
// step the simulation, writing frames at the output times and probes as asked.
#include <chrono>
#include <iostream>
#include <memory>

#include "case_reader.hpp"
#include "commands.h"
#include "errors.hpp"
#include "mpsRunOutput.h"
#include "progress_line.h"
#include "run_summary.h"
#include "build_scene.hpp"
#include "simulation.hpp"

namespace {

struct RunArguments {
  mps::CaseRequest request;
  std::string out;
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
    } else if (!arg.empty() && arg[0] == '-') {
      throw mps::InputError("mps run: unknown option '" + arg + "' (valid: --out, --preset, --set, --quiet)");
    } else if (a.request.path.empty()) {
      a.request.path = arg;
    } else {
      throw mps::InputError("mps run: a second case file '" + arg + "' (give one case)");
    }
  }
  if (a.request.path.empty()) throw mps::InputError("mps run: no case file given (mps run CASE.json)");
  return a;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Probes are sampled at step 0 and then every probe_interval (every step when 0).
class ProbeSampler {
 public:
  ProbeSampler(const mps::Simulation& sim, mpsRunOutput& output) : sim_(sim), output_(output) {}
  void sample_if_due() {
    const double interval = sim_.spec().time.probe_interval;
    const long step = sim_.steps();
    if (interval > 0.0 && step > 0 && step < next_step_) return;
    output_.WriteProbes(sim_.time(), sim_.probes().read(sim_.particles()));
    if (interval > 0.0) next_step_ = sim_.steps_to_reach(static_cast<double>(++samples_) * interval);
  }

 private:
  const mps::Simulation& sim_;
  mpsRunOutput& output_;
  long next_step_ = 0;
  long samples_ = 0;
};

}  // namespace

int mps_run(const std::vector<std::string>& args) {
  RunArguments arguments;
  std::unique_ptr<mps::Simulation> simulation;
  nlohmann::json resolved;
  try {
    arguments = parse_arguments(args);
    resolved = mps::resolve_case_json(arguments.request);
    const mps::CaseSpec spec = mps::parse_case(resolved, arguments.request.path);
    // geometry/ builds boxes and mesh shapes alike; its warnings (repairs, overlaps) go to stderr.
    mps::geometry::Scene scene = mps::geometry::build_scene(spec);
    for (const auto& w : scene.warnings) std::cerr << "mps: warning: " << w << "\n";
    simulation = std::make_unique<mps::Simulation>(spec, std::move(scene.particles));
  } catch (const mps::InputError& e) {
    std::cerr << "mps: " << e.what() << "\n";
    return 2;
  }
  mps::Simulation& sim = *simulation;
  if (arguments.out.empty()) {
    arguments.out = "out/" + sim.spec().name + (arguments.request.preset.empty() ? "" : "-" + arguments.request.preset);
  }
  const auto start = std::chrono::steady_clock::now();
  double output_s = 0.0;
  std::string status = "completed";
  int code = 0;
  try {
    mpsRunOutput output(arguments.out, sim.probes().columns());
    output.WriteText("case.json", resolved.dump(2) + "\n");
    ProbeSampler probes(sim, output);
    ProgressLine progress(!arguments.quiet);
    const double end = sim.spec().time.end;
    try {
      for (double t : sim.output_times()) {
        sim.advance_to(t, [&] {
          const auto t0 = std::chrono::steady_clock::now();
          probes.sample_if_due();
          output_s += seconds_since(t0);
          const auto& st = sim.statistics();
          progress.update(sim.time(), end, st.steps, st.courant, st.solver_iterations_last);
        });
        const auto t0 = std::chrono::steady_clock::now();
        if (sim.steps() == 0) probes.sample_if_due();
        output.WriteFrame(sim.particles(), t);
        output_s += seconds_since(t0);
      }
    } catch (const mps::SimulationFailure& e) {
      status = std::string("stopped: ") + e.what();
      code = 1;
    }
    progress.finish();
    output.WriteText("summary.json", run_summary(sim, status, seconds_since(start), output_s).dump(2) + "\n");
  } catch (const std::runtime_error& e) {
    std::cerr << "mps: " << e.what() << "\n";
    return 1;
  }
  if (code != 0) {
    std::cerr << "mps: " << status << " (the last good frame is kept in " << arguments.out << ")\n";
  } else if (!arguments.quiet) {
    std::cerr << "mps: completed " << sim.steps() << " steps; results in " << arguments.out << "\n";
  }
  return code;
}
