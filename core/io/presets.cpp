#include "io/presets.hpp"

namespace mps {

namespace {

// A preset replaces the case's solver choices; the options its pressure does not use are
// removed (null in a merge patch), since the case reader refuses them (e.g. a linear-solver
// setting with the explicit eos).
nlohmann::json removing(nlohmann::json solver, const std::vector<const char*>& unused) {
  for (const char* key : unused) solver[key] = nullptr;
  return solver;
}

// What the review's three simulations share: the gradient of eq. 18, the free surface of eq. 31, the
// pair parameters of the collision step and the walls as Poisson unknowns; `own` adds the rest (and
// accurate, which starts from them, replaces the first two).
nlohmann::json review_solver(const nlohmann::json& own, const std::vector<const char*>& unused) {
  nlohmann::json solver = {{"gradient", "sanchez_mondragon"},
                           {"free_surface", "pnd_beta"},
                           {"beta", 0.97},
                           {"collision_distance", 0.5},
                           {"restitution", 0.2},
                           {"wall_pressure", "solved"}};
  solver.update(own);
  return removing(solver, unused);
}

// The radii (number density, gradient, Laplacian) of the presets with the smooth kernels 5 and 6, which
// put almost no weight on the 2 l0 shell at 2.1 l0 (presets() below).
nlohmann::json smooth_kernel_radii() { return {{"number_density", 3.1}, {"gradient", 3.1}, {"laplacian", 3.1}}; }

}  // namespace

const std::vector<Preset>& presets() {
  // Defaults the review leaves out, each measured on the coarse dam break (case_small.json to
  // t = 1 s, one run per value; issue 3 report has the tables):
  // - radii 2.1 / 2.1 / 4.0 l0 (n / gradient / Laplacian; Koshizuka et al. 1998, EQUATIONS.md A)
  //   for the original MPS. The smooth kernels 5 and 6 put almost no weight on the 2 l0 shell at
  //   re = 2.1 l0 (kernel 5: w(2 l0)/w(l0) = 0.002), so their presets use 3.1 l0 (MPS-Basic, [Poly]).
  //   paper-divergence at 2.1 l0 lost 2 of 1500 particles in the still tank (hydrostatic case, 2 s;
  //   none at 3.1 l0), though on the coarse dam break it kept particles farther from the walls
  //   (closer than l0/2 to the wall surface: 1 particle-frame in 5 runs vs 9-21 in each of 5 runs
  //   at 3.1 l0) and took 45% more CG iterations; the pressure at P was a little nearer the
  //   experiment at 3.1 l0 (smoothed RMS error 0.36-0.40 vs 0.41-0.44 rho g H). paper-wc at 2.1 l0:
  //   the pressure at P is noisier (noise index 0.57 vs 0.35 rho g H) for the same RMS error.
  // - solver tolerance 1e-8 relative (the case's CG setting): 1e-6 saves 20% of the iterations and
  //   moves the plateau pressure at P by up to 12%.
  // - gamma of eq. 28: 0.01, the low end of Lee et al. (2011)'s 0.01-0.05. At 3.1 l0 all three of
  //   0.01, 0.02, 0.05 give the same pressure at P (smoothed RMS error 0.36-0.38 rho g H); 0.05
  //   lost a particle, 0.02 had fewer near the walls (10 vs 21 particle-frames): no clear winner.
  // - sound speed of eq. 29: 12 m/s, the most the review's dt = 0.0004 s allows at l0 = 0.012 m
  //   under the acoustic limit c0 dt/l0 <= 0.4. On that dam break to 1 s, 20 m/s (0.67) blew up at
  //   t = 0.51 s (Courant number 6.2); 12 m/s completes (Courant 0.55, 1 particle of 5000 lost). On
  //   the coarse one 12, 15 and 20 m/s are all stable, the plateau at P nearest the experiment at
  //   12 m/s. It is below the usual c0 >= 10 u_max (~50 m/s here), which would need dt <= 0.0001 s:
  //   the review's dt makes this MPS noticeably compressible.
  // - collision wall_surface for paper-divergence and paper-wc (issue 3; core/collision/collision_model.hpp). With the
  //   pair collision of [mps.c] the full dam break (l0 = 0.012 m, to 1 s) lost particles through the
  //   walls: paper-divergence 4 (the surge front hits the right wall at 4.3 m/s midway between two wall
  //   particles; the smooth kernel 5 with gamma 0.01 gives no stiff short-range pressure), paper-wc 1
  //   and 1 more left inside the right wall; with wall_surface none, and no fluid particle outside the
  //   tank in any frame (paper-wc also needs the sps_les stress fix of velocity_operators.hpp: without
  //   it lone particles sliding on the now smooth wall ran up the right wall, 5 lost out of the top).
  //   paper-original keeps the pair collision, which loses none there; with wall_surface it loses none
  //   too (max Courant 0.81 against 0.65), but the pressure at P moves (mean over 0.8-0.9 s 0.27 against
  //   0.21 rho g H), and with the wall normal taken over its 4 l0 search radius instead of 2.1 l0 it
  //   lost 3 at the floor-wall corner.
  // - paper-original: collision koshizuka, 0.5 l0, restitution 0.2 (and the same pair parameters for the
  //   wall_surface of the other two). The PND algorithm the review's original MPS follows (Koshizuka et
  //   al. 1998, [mps.c]; EQUATIONS.md B, step 3) has this collision step, and without it the validation's
  //   dam break (l0 0.024 m, dt 2.8 ms) stops at t* 2.5 (Courant 3.25) instead of t* 5.7. A
  //   preset that left it to the case was a different model on each case (the dam break's koshizuka,
  //   the still tank's none).
  // - wall_pressure solved for all three, poisson_moment none for the Poisson two: the review's walls
  //   are Poisson unknowns like the fluid (EQUATIONS.md C, "Wall particles") and its Laplacian is eq. 14
  //   as printed; the hydrostatic continuation (Adami et al. 2012) and the moment term are not the review.
  //   The linear solver stays the case's: any solve that meets its tolerance gives the same model.
  // - no time step: the case's time.dt (or time.adaptive) decides. Each preset carries the largest
  //   stable C = dt sqrt(2 g H) / l0 of docs/stability.md's table (the smallest over its three l0,
  //   coarse dam break to t* 7.5), and a run whose C is above it is warned at the start
  //   (time_step_limits.cpp). The review's dt was 1.4 ms (0.4 ms for paper-wc) at l0 = 0.012 m.
  static const std::vector<Preset> all = {
      {"paper-original",
       "review section 2, original MPS: gradient 18, PPE 25, lambda 30, Laplacian 14, kernel 3, koshizuka collision",
       {{"solver", review_solver({{"kernel", "koshizuka"},
                                  {"pressure", "pnd"},
                                  {"lambda", "corrected"},
                                  {"laplacian", "standard"},
                                  {"turbulence", "none"},
                                  {"collision", "koshizuka"},
                                  {"poisson_moment", "none"},
                                  {"radii", {{"number_density", 2.1}, {"gradient", 2.1}, {"laplacian", 4.0}}}},
                                 {"gamma", "sound_speed"})}},
       0.604},
      {"paper-divergence",
       "review section 2, divergence MPS: gradient 18, PPE 28 (gamma 0.01), lambda 30, Laplacian 14, kernel 5, "
       "wall_surface collision",
       {{"solver", review_solver({{"kernel", "lee"},
                                  {"pressure", "mixed"},
                                  {"gamma", 0.01},
                                  {"collision", "wall_surface"},
                                  {"lambda", "corrected"},
                                  {"laplacian", "standard"},
                                  {"turbulence", "none"},
                                  {"poisson_moment", "none"},
                                  {"radii", smooth_kernel_radii()}},
                                 {"relaxation", "sound_speed"})}},
       1.083},
      {"paper-wc",
       "review section 2, weakly compressible MPS: EOS 29 (gamma 7, c0 12 m/s), gradient 18, Laplacian 21, "
       "kernel 6, sps_les, wall_surface collision",
       {{"solver", review_solver({{"kernel", "shakibaeinia"},
                                  {"pressure", "eos"},
                                  {"sound_speed", 12.0},
                                  {"collision", "wall_surface"},
                                  {"lambda", "standard"},
                                  {"laplacian", "xu_jin"},
                                  {"turbulence", "sps_les"},
                                  {"radii", smooth_kernel_radii()}},
                                 {"linear_solver", "relaxation", "compressibility", "gamma", "poisson_moment"})}},
       0.336},
      // Beyond the review (issue 26): the catalogue's most accurate combination for violent flows found on
      // the MARIN dam break against the converged 2D solution (docs/validation.md, "The accurate preset"),
      // then checked unchanged on the still tank, the surge front and the 3D dam break. The PND algorithm
      // of paper-original (eq. 25 at r*, the pair collision replaced by the wall surface) with: kernel 5
      // at 3.1 l0 for every operator (kernel 3 at 2.1 l0 gives the pressure noise that eq. 18's partner
      // term turns into a still-tank floor 12-18 % high, growing as l0 falls); the gradient of eq. 16
      // (eq. 18's partner term pushes each particle away from its least-pressure neighbour, so a still
      // tank reads high by a share that grows as l0 falls: +0.4, +0.8, +1.7 % at H/15, H/30, H/60 with
      // this kernel, against -0.9, +0.1, +0.3 % for eq. 16); the higher-order Laplacian of eq. 20,
      // calibrated on the lattice; the free surface of Lee et al. 2011 (neighbour_count): with eq. 31 at
      // 3.1 l0 the particles under the surface flicker in and out of p = 0, which is most of the sensors'
      // noise (0.08 p* at l0 0.012 against 0.03-0.04 with it, the plateau unchanged within 1 point).
      // Stable to C 1.32 (docs/stability.md); accurate to the converged solution at C 0.2 (its study dt).
      {"accurate",
       "beyond the review: PPE 25 at r*, gradient 16, Laplacian 20 (lattice-calibrated), kernel 5 at 3.1 l0, "
       "lambda 30, Lee et al. 2011 free surface, wall_surface collision",
       {{"solver", review_solver({{"kernel", "lee"},
                                  {"pressure", "pnd"},
                                  {"gradient", "pmin"},
                                  {"free_surface", "neighbour_count"},
                                  {"lambda", "corrected"},
                                  {"laplacian", "khayyer_gotoh"},
                                  {"turbulence", "none"},
                                  {"collision", "wall_surface"},
                                  {"poisson_moment", "none"},
                                  {"radii", smooth_kernel_radii()}},
                                 {"gamma", "sound_speed"})}},
       1.317},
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
