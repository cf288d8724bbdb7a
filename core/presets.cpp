#include "presets.hpp"

namespace mps {

const std::vector<Preset>& presets() {
  // Interaction radii: 2.1 l0 for the number density and the gradient, 4.0 l0 for the
  // Laplacian (Koshizuka et al. 1998, EQUATIONS.md section A).
  static const std::vector<Preset> all = {
      {"paper-original",
       "review section 2, original MPS: gradient 18, PPE 25, lambda 30, Laplacian 14, kernel 3, dt 0.0014 s",
       {{"solver",
         {{"kernel", "koshizuka"},
          {"gradient", "sanchez_mondragon"},
          {"pressure", "pnd"},
          {"lambda", "corrected"},
          {"laplacian", "standard"},
          {"free_surface", "pnd_beta"},
          {"beta", 0.97},
          {"turbulence", "none"},
          {"radii", {{"number_density", 2.1}, {"gradient", 2.1}, {"laplacian", 4.0}}}}},
        {"time", {{"dt", 0.0014}}}}},
  };
  return all;
}

const Preset* find_preset(const std::string& name) {
  for (const auto& p : presets()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace mps
