// Operators on a velocity field built on the MPS gradient sum (pair_gradient_sum.hpp).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"
#include "parallel/particle_shares.hpp"

namespace mps {

using Mat3 = Eigen::Matrix3d;

// Each operator's loop on the caller's `shares` (particle_shares.hpp).

// Eq. 13: <div u>_i = (d/n0) sum_j (u_ij . r_ij) w_ij / r^2, for the particles that carry
// pressure (the divergence sources of eqs. 27-28); zero for the others.
void velocity_divergence(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                         const OperatorScale& scale, const std::vector<Vec3>& velocity,
                         std::vector<double>& divergence, ParticleShares& shares);

// Eq. 36: (du_a/dx_b)_i = (d/n0) sum_j (u_a,j - u_a,i)(x_b,j - x_b,i) w_ij / r^2 for fluid particles.
void velocity_gradient(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                       const OperatorScale& scale, const std::vector<Vec3>& velocity, std::vector<Mat3>& gradient,
                       ParticleShares& shares);

// EQUATIONS.md eq. 37 form (a): (div tau)_a,i = (d/n0) sum_j (tau_ab,j - tau_ab,i) x_b,ij w_ij / r^2
// for fluid particles, over their fluid neighbours: the walls, whose stress is not computed, count as
// carrying the stress of the fluid next to them (zero normal gradient). Counted with a zero stress,
// they added -tau_i . sum_walls r_ij w_ij / r^2, which pushes a particle sheared by the wall along its
// own velocity (issue 3: lone particles of the dam break, paper-wc, ran up its right wall at 30 m/s).
void tensor_divergence(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                       const OperatorScale& scale, const std::vector<Mat3>& tensor, std::vector<Vec3>& divergence,
                       ParticleShares& shares);

}  // namespace mps
