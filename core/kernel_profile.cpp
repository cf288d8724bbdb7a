#include "kernel.hpp"

namespace mps {

double ProfileKernel::amplitude(double) const { return 1.0; }

double ProfileKernel::weight(double r, double re) const {
  if (r >= re) return 0.0;
  return amplitude(re) * profile(r / re).f;
}

double ProfileKernel::derivative(double r, double re) const {
  if (r >= re) return 0.0;
  return amplitude(re) * profile(r / re).df / re;
}

double ProfileKernel::second_derivative(double r, double re) const {
  if (r >= re) return 0.0;
  return amplitude(re) * profile(r / re).d2f / (re * re);
}

}  // namespace mps
