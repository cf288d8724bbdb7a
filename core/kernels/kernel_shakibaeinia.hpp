// Eq. 6, Shakibaeinia & Jin (2010), the WC-MPS kernel: w = (1 - r/re)^3, finite at r = 0.
#pragma once
#include "kernels/kernel.hpp"

namespace mps {

class KernelShakibaeinia final : public ProfileKernel<KernelShakibaeinia> {
 public:
  KernelProfile profile(double q) const {
    const double s = 1.0 - q;
    return {s * s * s, -3.0 * s * s, 6.0 * s};
  }
};

}  // namespace mps
