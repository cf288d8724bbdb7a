// Turbulence closures (review eqs. 34-41): the (1/rho) div tau term of eq. 34, added to the
// explicit acceleration of u* (Simulation::predict_velocity). Laminar flow has no object.
#pragma once
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "operators/operator_scale.hpp"

namespace mps {

class TurbulenceModel {
 public:
  virtual ~TurbulenceModel() = default;
  // Adds (1/rho) div tau from the velocity u^n to `acceleration` (fluid particles); a model
  // with transported fields (k-epsilon) advances them by dt here.
  virtual void add_acceleration(const Particles& particles, const NeighbourSearch& neighbours, const Kernel& kernel,
                                const ReferenceScales& scales, double dt, std::vector<Vec3>& acceleration) = 0;
};

}  // namespace mps
