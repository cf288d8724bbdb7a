#include "mpsPolyDataParticles.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>

#include <stdexcept>
#include <string>

namespace {
vtkDataArray* required_array(vtkPointSet* input, const char* name) {
  vtkDataArray* array = input->GetPointData()->GetArray(name);
  if (!array) throw std::runtime_error(std::string("the input has no point array '") + name + "' (an MPS particles output)");
  return array;
}
}  // namespace

mps::Particles mpsPolyDataParticles(vtkPointSet* input) {
  mps::Particles particles;
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0) return particles;
  vtkDataArray* type = required_array(input, "type");
  vtkDataArray* pressure = required_array(input, "pressure");
  for (vtkIdType i = 0; i < n; ++i) {
    double x[3];
    input->GetPoint(i, x);
    particles.add(mps::Vec3(x[0], x[1], x[2]), mps::Vec3::Zero(),
                  static_cast<mps::ParticleType>(static_cast<int>(type->GetTuple1(i))));
    particles.pressure[i] = pressure->GetTuple1(i);
  }
  // A 2D case lies in z = 0 (mpsParticlePolyData keeps it there); anything else is 3D.
  double bounds[6];
  input->GetBounds(bounds);
  particles.dimension = bounds[4] == 0.0 && bounds[5] == 0.0 ? 2 : 3;
  return particles;
}
