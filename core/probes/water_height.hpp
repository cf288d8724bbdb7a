// A water-height gauge (a wave gauge): the free-surface height at a point of the floor plan.
//
// Definition. The gauge is the vertical line through its point ("foot", the gauge's zero, normally
// on the floor), vertical meaning against gravity. Its column is the fluid particles above the foot
// whose distance
// from that line is at most one l0 (in 3D a disc of radius l0 holds 3-5 lattice columns, in 2D the
// strip |x - x_g| <= l0 holds 2-3, so a single particle's jitter does not decide the reading, and
// a sloping surface reads high by at most slope x l0). Climbing from the foot through the column's
// particles in order of elevation e (measured from the foot), the water ends at the first gap of
// more than 2 l0 between successive particles (between the foot and the first one): a particle of
// standing water has another within about l0 above or below it, while a drop or a jet above an air
// gap is not water standing at the gauge (as in wall_water.py's contiguous column). The reading is
// the top particle's elevation plus l0/2, the half cell that particle stands for (a still tank of
// depth D on the lattice reads D: its top particle sits at D - l0/2).
//
// No water: 0. A column whose lowest particle is more than 2 l0 above the foot (a jet passing
// over the gauge) reads 0 too.
#pragma once
#include "model/particles.hpp"

namespace mps {

// Height [m] of the water standing on `foot` along the unit vector `up`, for particle spacing l0.
double water_height(const Particles& particles, const Vec3& foot, const Vec3& up, double l0);

}  // namespace mps
