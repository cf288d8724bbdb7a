// The three bounds of an explicit MPS step (EQUATIONS.md section D), checked before a run starts:
// - Courant: dt <= C l0 / u_max, u_max estimated as sqrt(2 g H) from the fluid's height H (the speed
//   of a particle falling H: a dam-break front or a splash reaches about that), plus any initial speed;
// - viscous: nu dt <= lambda / (2 d), the von Neumann bound of the explicit eq. 14;
// - acoustic (explicit EOS pressure only): dt <= C l0 / c0.
// A preset's own measured limit (CaseSpec::preset_stable_courant), above the Courant bound's C, is named on
// the Courant line when dt breaks it too.
// Each violated bound gives one line saying the number, the bound and the largest dt that keeps it.
#pragma once
#include <string>
#include <vector>

#include "model/case_spec.hpp"
#include "operators/operator_scale.hpp"

namespace mps {

// C of the Courant bound: MPS-Basic warns above 0.3 (EQUATIONS.md D; [Poly] uses 0.2).
constexpr double kCourantWarning = 0.3;
// C of the acoustic bound: the top of the 0.1-0.4 range of WC-MPS and EMPS (EQUATIONS.md D).
constexpr double kAcousticCourantWarning = 0.4;

// The Courant number above which a step stops the run as blown up: the fewest wall layers of any
// wall of the scene (tanks, solid boxes, solids), since a particle that moves farther than that in
// one step can cross the wall (and at that speed the step resolves nothing); 2, a wall's default
// layers, in a scene without walls.
int blow_up_courant_limit(const CaseSpec& spec);

// The speed a step must resolve: sqrt(2 g H) over the fluid's height H, or the fastest initial speed.
double estimated_max_speed(const Particles& particles, const Vec3& gravity);

// The largest dt of the Courant bound with the given C (adaptive steps use it with the case's C).
double courant_time_step(double courant, double l0, double speed);

// One line per violated bound; none when dt keeps all three. sound_speed 0: no acoustic bound.
std::vector<std::string> time_step_warnings(const CaseSpec& spec, const Particles& particles,
                                            const OperatorScale& laplacian, double sound_speed);

}  // namespace mps
