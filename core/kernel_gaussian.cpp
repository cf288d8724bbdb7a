#include "kernel_gaussian.hpp"

#include <cmath>

namespace mps {

KernelGaussian::KernelGaussian(double a) : a_(a), tail_(std::exp(-a)) {}

ProfileKernel::Profile KernelGaussian::profile(double q) const {
  const double e = std::exp(-a_ * q * q) / (1.0 - tail_);
  return {e - tail_ / (1.0 - tail_), -2.0 * a_ * q * e, -2.0 * a_ * (1.0 - 2.0 * a_ * q * q) * e};
}

}  // namespace mps
