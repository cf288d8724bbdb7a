#include "probes/probe_kinds.hpp"

namespace mps {

const std::vector<ProbeKindEntry>& probe_kinds() {
  static const std::vector<ProbeKindEntry> all = {
      {ProbeKind::wall_pressure, "wall_pressure",
       "pressure [Pa] of the nearest wall particle (and NAME_sensor, the sensor face's mean)"},
      {ProbeKind::water_height, "water_height",
       "free-surface height [m] above the gauge's point, against gravity (water_height.hpp)"},
  };
  return all;
}

std::vector<std::string> probe_kind_names() {
  std::vector<std::string> names;
  for (const auto& k : probe_kinds()) names.push_back(k.name);
  return names;
}

const ProbeKindEntry* find_probe_kind(const std::string& name) {
  for (const auto& k : probe_kinds()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

}  // namespace mps
