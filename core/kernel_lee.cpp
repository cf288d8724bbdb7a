#include "kernel_lee.hpp"

namespace mps {

ProfileKernel::Profile KernelLee::profile(double q) const {
  const double s = 1.0 - q * q;
  return {s * s * s, -6.0 * q * s * s, -6.0 * s * s + 24.0 * q * q * s};
}

}  // namespace mps
