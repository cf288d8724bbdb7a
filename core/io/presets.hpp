// The review's three simulations as presets: patches over a case's "solver"
// and "time" sections (DESIGN.md lists them; defaults the paper leaves out are
// documented where they are set).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mps {

struct Preset {
  std::string name;
  std::string description;
  nlohmann::json patch;  // merged into the case (RFC 7386 merge patch)
};

const std::vector<Preset>& presets();
// nullptr when there is no preset of that name.
const Preset* find_preset(const std::string& name);

}  // namespace mps
