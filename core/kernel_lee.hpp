// Eq. 5, Lee et al. (2011): w = (1 - r/re)^3 (1 + r/re)^3 = (1 - q^2)^3, smooth with
// w(re) = w'(re) = 0, so neighbours entering the radius do not jolt the number density.
#pragma once
#include "kernel.hpp"

namespace mps {

class KernelLee final : public ProfileKernel {
 protected:
  Profile profile(double q) const override;
};

}  // namespace mps
