#include "presets.hpp"

namespace mps {

namespace {

// A preset replaces the case's solver choices; the options its pressure does not use are
// removed (null in a merge patch), since the case reader refuses them (e.g. a linear-solver
// setting with the explicit eos).
nlohmann::json removing(nlohmann::json solver, const std::vector<const char*>& unused) {
  for (const char* key : unused) solver[key] = nullptr;
  return solver;
}

}  // namespace

const std::vector<Preset>& presets() {
  // Defaults the review leaves out, each measured (issue 3 report):
  // - radii 2.1 / 2.1 / 4.0 l0 (n / gradient / Laplacian; Koshizuka et al. 1998, EQUATIONS.md A)
  //   for the original MPS; the smooth kernels 5 and 6 vanish with their derivative at re and
  //   put little weight beyond 2 l0, so their presets use 3.1 l0 throughout (MPS-Basic, [Poly]).
  // - solver tolerance 1e-8 relative (the case's CG setting; the mean iteration count is reported).
  // - gamma of eq. 28: 0.01, the low end of Lee et al. (2011)'s 0.01-0.05.
  // - sound speed of eq. 29: 20 m/s, about 4 times the dam break's largest speed (~5 m/s);
  //   the acoustic Courant number c0 dt/l0 is 0.67 at dt = 0.0004 s, l0 = 0.012 m.
  static const std::vector<Preset> all = {
      {"paper-original",
       "review section 2, original MPS: gradient 18, PPE 25, lambda 30, Laplacian 14, kernel 3, dt 0.0014 s",
       {{"solver", removing({{"kernel", "koshizuka"},
                             {"gradient", "sanchez_mondragon"},
                             {"pressure", "pnd"},
                             {"lambda", "corrected"},
                             {"laplacian", "standard"},
                             {"free_surface", "pnd_beta"},
                             {"beta", 0.97},
                             {"turbulence", "none"},
                             {"radii", {{"number_density", 2.1}, {"gradient", 2.1}, {"laplacian", 4.0}}}},
                            {"gamma", "sound_speed"})},
        {"time", {{"dt", 0.0014}}}}},
      {"paper-divergence",
       "review section 2, divergence MPS: gradient 18, PPE 28 (gamma 0.01), lambda 30, Laplacian 14, kernel 5, "
       "dt 0.0014 s",
       {{"solver", removing({{"kernel", "lee"},
                             {"gradient", "sanchez_mondragon"},
                             {"pressure", "mixed"},
                             {"gamma", 0.01},
                             {"lambda", "corrected"},
                             {"laplacian", "standard"},
                             {"free_surface", "pnd_beta"},
                             {"beta", 0.97},
                             {"turbulence", "none"},
                             {"radii", {{"number_density", 3.1}, {"gradient", 3.1}, {"laplacian", 3.1}}}},
                            {"relaxation", "sound_speed"})},
        {"time", {{"dt", 0.0014}}}}},
      {"paper-wc",
       "review section 2, weakly compressible MPS: EOS 29 (gamma 7, c0 20 m/s), gradient 18, Laplacian 21, "
       "kernel 6, sps_les, dt 0.0004 s",
       {{"solver", removing({{"kernel", "shakibaeinia"},
                             {"gradient", "sanchez_mondragon"},
                             {"pressure", "eos"},
                             {"sound_speed", 20.0},
                             {"lambda", "standard"},
                             {"laplacian", "xu_jin"},
                             {"free_surface", "pnd_beta"},
                             {"beta", 0.97},
                             {"turbulence", "sps_les"},
                             {"radii", {{"number_density", 3.1}, {"gradient", 3.1}, {"laplacian", 3.1}}}},
                            {"linear_solver", "relaxation", "compressibility", "gamma"})},
        {"time", {{"dt", 0.0004}}}}},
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
