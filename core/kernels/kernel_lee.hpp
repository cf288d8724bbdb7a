// Eq. 5, Lee et al. (2011): w = (1 - r/re)^3 (1 + r/re)^3 = (1 - q^2)^3, smooth with
// w(re) = w'(re) = 0, so neighbours entering the radius do not jolt the number density.
#pragma once
#include "kernels/kernel.hpp"

namespace mps {

class KernelLee final : public ProfileKernel<KernelLee> {
 public:
  KernelProfile profile(double q) const {
    const double s = 1.0 - q * q;
    return {s * s * s, -6.0 * q * s * s, -6.0 * s * s + 24.0 * q * q * s};
  }
};

}  // namespace mps
