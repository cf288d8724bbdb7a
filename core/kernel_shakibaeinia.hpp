// Eq. 6, Shakibaeinia & Jin (2010), the WC-MPS kernel: w = (1 - r/re)^3, finite at r = 0.
#pragma once
#include "kernel.hpp"

namespace mps {

class KernelShakibaeinia final : public ProfileKernel {
 protected:
  Profile profile(double q) const override;
};

}  // namespace mps
