// Eq. 3, Koshizuka & Oka (1996): w = re/r - 1 for r < re.
#pragma once
#include "kernels/kernel.hpp"

namespace mps {

class KernelKoshizuka final : public Kernel {
 public:
  double weight(double r, double re) const override;
  void weights(const double* r, std::size_t count, double re, double* w) const override;
  double derivative(double r, double re) const override;
  double second_derivative(double r, double re) const override;
};

}  // namespace mps
