#include "kernel_shakibaeinia.hpp"

namespace mps {

ProfileKernel::Profile KernelShakibaeinia::profile(double q) const {
  const double s = 1.0 - q;
  return {s * s * s, -3.0 * s * s, 6.0 * s};
}

}  // namespace mps
