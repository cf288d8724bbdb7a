// Weight functions w(r) of MPS (review eqs. 3-7). A kernel is zero for r >= re.
#pragma once
#include <memory>
#include <string>

namespace mps {

class Kernel {
 public:
  virtual ~Kernel() = default;
  virtual double weight(double r, double re) const = 0;
  // dw/dr, used by the higher-order operators.
  virtual double derivative(double r, double re) const = 0;
};

}  // namespace mps
