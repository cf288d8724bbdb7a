// Eq. 4, Belytschko et al. (1996): Gaussian weight. As printed it jumps at re; this is
// Belytschko's continuous form (EQUATIONS.md), shifted by its value at re and scaled so that
// w(0) = 1: w = (exp(-a q^2) - exp(-a)) / (1 - exp(-a)), q = r/re. The review gives no a;
// a = 4 puts re at two standard widths (re/2 = sqrt(2) sigma), so the weight is not
// concentrated on the nearest ring alone at re = 2.1 l0.
#pragma once
#include <cmath>

#include "kernels/kernel.hpp"

namespace mps {

class KernelGaussian final : public ProfileKernel<KernelGaussian> {
 public:
  explicit KernelGaussian(double a = 4.0) : a_(a), tail_(std::exp(-a)) {}
  KernelProfile profile(double q) const {
    const double e = std::exp(-a_ * q * q) / (1.0 - tail_);
    return {e - tail_ / (1.0 - tail_), -2.0 * a_ * q * e, -2.0 * a_ * (1.0 - 2.0 * a_ * q * q) * e};
  }

 private:
  double a_;
  double tail_;  // exp(-a)
};

}  // namespace mps
