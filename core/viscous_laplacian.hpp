// Laplacian models of the velocity for the viscous term nu <lap u> (review eq. 14;
// eqs. 20-21 come with the catalogue issue). Wall and dummy particles take part
// with their velocity (zero for fixed walls): the no-slip condition.
#pragma once
#include <vector>

#include "kernel.hpp"
#include "neighbour_search.hpp"
#include "operator_scale.hpp"

namespace mps {

class ViscousLaplacian {
 public:
  virtual ~ViscousLaplacian() = default;
  // laplacian_i = <lap u>_i for the fluid particles, zero elsewhere.
  virtual void apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                     const OperatorScale& scale, std::vector<Vec3>& laplacian) const = 0;
};

// Eq. 14, Koshizuka & Oka (1996): (2d/(lambda n0)) sum_j (u_j - u_i) w_ij, exact for
// quadratic fields on the lattice when lambda is the lattice sum.
class LaplacianStandard final : public ViscousLaplacian {
 public:
  void apply(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
             const OperatorScale& scale, std::vector<Vec3>& laplacian) const override;
};

}  // namespace mps
