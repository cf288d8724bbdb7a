// mps: run MPS cases and list the solver's catalogue.
#include <malloc.h>

#include <iostream>
#include <string>
#include <vector>

#include "commands.h"

namespace {
constexpr const char* kUsage =
    "usage: mps run CASE.json [--out DIR] [--preset NAME] [--set dotted.key=value ...] [--quiet]\n"
    "       mps run --resume DIR [--quiet]\n"
    "       mps list [--json]\n"
    "       mps particles GEOMETRY --l0 X --layers W,D --out FILE.vtp [--scale S] [--repair]\n";
}

int main(int argc, char** argv) {
  // One malloc arena for every thread: with one per thread, the arrays the OpenMP threads allocate
  // and free each step (the coarse matrix's rows, sort buffers) sit in the second thread's own
  // heap, which the main thread's allocations cannot reuse. With this (and the aggregation reading
  // positions in place) the dam break at l0 0.003 took 1000 B a particle on two threads, 1063
  // before (commit a987170's message). The steps allocate little, so the shared lock costs
  // nothing measurable.
  mallopt(M_ARENA_MAX, 1);
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "run") return mps_run(args);
  if (command == "list") return mps_list(args);
  if (command == "particles") return mps_particles(args);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "mps: unknown command '" << command << "' (valid: run, list, particles)\n";
  return 2;
}
