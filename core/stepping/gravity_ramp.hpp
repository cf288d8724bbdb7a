// physics.gravity_ramp_time: gravity switched on smoothly instead of at t = 0 (0: at once, the default).
// Why: a weakly compressible fluid (eq. 29) is built on the unloaded lattice, n = n0 and p = 0
// everywhere, so full gravity at t = 0 drops the column onto its floor and starts an acoustic
// wave (period 4H/c0 in a column of depth H). Loading the column over t_ramp >> 4H/c0 is
// quasi-static: an undamped mode of angular frequency w loaded by the profile below keeps a
// residual oscillation of about pi^2 / ((w t_ramp)^2 - pi^2) of its static deflection (~1 % for
// 4H/c0 = 0.1 s, t_ramp = 0.5 s), against 100 % for a step. The profile,
// g(t) = g (1/2)[sin((t/t_ramp - 1/2) pi) + 1], smooth at both ends, is the one weakly compressible
// SPH uses to load its hydrostatic tank (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057, the
// "damping" of the body force). Measured in the still tank (eq. 29, eq. 17, kernel 6 at 3.1 l0,
// c0 25 m/s, dt 0.2 ms, nu 5e-3 m2/s): t_ramp 0.5 s takes the floor pressure's scatter over the last
// 0.5 s from 10.6 % to 0.5 % of rho g H and the largest kinetic energy from 3.3 to 0.67 J/m. It does
// not by itself keep eq. 29 still: core/pressure/pressure_eos.hpp.
#pragma once

namespace mps {

// The fraction of gravity acting at time t: 0 at t = 0, 1 from t = ramp_time on; 1 when ramp_time <= 0.
double gravity_ramp_factor(double time, double ramp_time);

}  // namespace mps
