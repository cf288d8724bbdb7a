#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

#include "commands.h"
#include "io/presets.hpp"
#include "stepping/catalogue.hpp"

namespace {

// Each key a preset's patch sets, dotted (solver.radii.gradient = 3.1), or "removed" for a null.
void print_patch(const nlohmann::json& patch, const std::string& prefix) {
  for (const auto& [key, value] : patch.items()) {
    if (value.is_object()) {
      print_patch(value, prefix + key + ".");
    } else {
      std::cout << "    " << prefix << key << (value.is_null() ? " removed" : " = " + value.dump()) << "\n";
    }
  }
}

}  // namespace

int mps_list(const std::vector<std::string>& args) {
  const bool as_json = !args.empty() && args[0] == "--json";
  if (!args.empty() && (!as_json || args.size() > 1)) {
    std::cerr << "mps list: unknown argument '" << args.back() << "' (valid: --json)\n";
    return 2;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& category : mps::catalogue()) {
    for (const auto& e : category.entries) out[category.name][e.name] = e.description;
  }
  for (const auto& p : mps::presets()) {
    out["preset"][p.name] = {{"description", p.description},
                             {"patch", p.patch},
                             {"largest_stable_courant", p.largest_stable_courant}};
  }
  if (as_json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const auto& [category, entries] : out.items()) {
    std::cout << category << ":\n";
    for (const auto& [name, description] : entries.items()) {
      const auto& text = description.is_object() ? description["description"] : description;
      std::cout << "  " << std::left << std::setw(20) << name << " " << text.get<std::string>() << "\n";
      if (!description.is_object()) continue;
      print_patch(description["patch"], "");
      std::cout << "    time.dt is the case's; warned above C = dt sqrt(2 g H) / l0 = "
                << description["largest_stable_courant"].get<double>() << " (docs/stability.md)\n";
    }
  }
  return 0;
}
