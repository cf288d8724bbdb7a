// What an operator needs of its interaction radius: re in metres and the
// reference values n0 and lambda computed on the initial lattice for that re.
#pragma once

namespace mps {

struct OperatorScale {
  double re = 0.0;
  double n0 = 0.0;
  double lambda = 0.0;
};

struct ReferenceScales {
  OperatorScale number_density;  // n0 of the free-surface rule and the PND source
  OperatorScale gradient;
  OperatorScale laplacian;       // viscosity and the Poisson equation's left side
};

}  // namespace mps
