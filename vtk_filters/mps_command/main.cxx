// mps: run MPS cases and list the solver's catalogue.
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
