#include "mpsParticlePolyData.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

namespace {
vtkSmartPointer<vtkDoubleArray> scalars(const char* name, vtkIdType n) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}
}  // namespace

vtkSmartPointer<vtkPolyData> mpsParticlePolyData(const mps::Particles& particles) {
  const auto n = static_cast<vtkIdType>(particles.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto velocity = vtkSmartPointer<vtkDoubleArray>::New();
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  auto pressure = scalars("pressure", n);
  auto density = scalars("number_density", n);
  auto type = vtkSmartPointer<vtkUnsignedCharArray>::New();
  type->SetName("type");
  type->SetNumberOfTuples(n);
  auto surface = vtkSmartPointer<vtkUnsignedCharArray>::New();
  surface->SetName("free_surface");
  surface->SetNumberOfTuples(n);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(n + 1);
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfTuples(n);
  // Point id[i] is particle i: the points come in the scene's order whatever order the run keeps
  // them in (it reorders them by cell, cell_order.hpp), so frames compare point by point.
  const bool numbered = particles.id.size() == particles.size();
  for (vtkIdType i = 0; i < n; ++i) {
    const vtkIdType o = numbered ? static_cast<vtkIdType>(particles.id[i]) : i;
    const auto& x = particles.position[i];
    const auto& u = particles.velocity[i];
    points->SetPoint(o, x[0], x[1], x[2]);
    velocity->SetTuple3(o, u[0], u[1], u[2]);
    pressure->SetValue(o, particles.pressure[i]);
    density->SetValue(o, particles.number_density[i]);
    type->SetValue(o, static_cast<unsigned char>(particles.type[i]));
    surface->SetValue(o, particles.free_surface[i]);
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  vertices->SetData(offsets, connectivity);

  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetVerts(vertices);
  auto* pd = output->GetPointData();
  pd->AddArray(pressure);
  pd->AddArray(velocity);
  pd->AddArray(type);
  pd->AddArray(density);
  pd->AddArray(surface);
  pd->SetActiveScalars("pressure");
  return output;
}

vtkSmartPointer<vtkPolyData> mpsParticlePolyData(const mps::Particles& particles,
                                                 const std::vector<mps::Vec3>& normals) {
  auto output = mpsParticlePolyData(particles);
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("normal");
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(normals.size()));
  for (std::size_t i = 0; i < normals.size(); ++i) {
    array->SetTuple3(static_cast<vtkIdType>(i), normals[i].x(), normals[i].y(), normals[i].z());
  }
  output->GetPointData()->AddArray(array);
  return output;
}
