#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

#include "commands.h"
#include "io/presets.hpp"
#include "stepping/catalogue.hpp"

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
  for (const auto& p : mps::presets()) out["preset"][p.name] = {{"description", p.description}, {"patch", p.patch}};
  if (as_json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const auto& [category, entries] : out.items()) {
    std::cout << category << ":\n";
    for (const auto& [name, description] : entries.items()) {
      const auto& text = description.is_object() ? description["description"] : description;
      std::cout << "  " << std::left << std::setw(20) << name << " " << text.get<std::string>() << "\n";
    }
  }
  return 0;
}
