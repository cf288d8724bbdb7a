// The review's three simulations as presets: patches over a case's "solver"
// section that set every model category (DESIGN.md lists them; defaults the paper
// leaves out are documented where they are set). The time step stays the case's.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mps {

struct Preset {
  std::string name;
  std::string description;
  nlohmann::json patch;  // merged into the case (RFC 7386 merge patch)
  // The largest stable C = dt sqrt(2 g H) / l0 measured for it (docs/stability.md); above it a run warns.
  double largest_stable_courant;
};

const std::vector<Preset>& presets();
// nullptr when there is no preset of that name.
const Preset* find_preset(const std::string& name);

}  // namespace mps
