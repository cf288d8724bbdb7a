#include "vtkMPSParticleLayers.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <exception>
#include <vector>

#include "build_scene.hpp"
#include "io/run_limits.hpp"
#include "mpsParticlePolyData.h"

namespace {

// The input's polygons and strips as geometry's triangle soup (points as they are).
mps::geometry::TriangleSoup triangle_soup(vtkPolyData* input) {
  vtkNew<vtkPolyData> surface;
  surface->ShallowCopy(input);  // a copy: the inner filter must not join the outer pipeline
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(surface);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkPolyData* mesh = triangles->GetOutput();
  mps::geometry::TriangleSoup soup;
  soup.points.reserve(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
    double x[3];
    mesh->GetPoint(i, x);
    soup.points.emplace_back(x[0], x[1], x[2]);
  }
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell()) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCurrentCell(n, ids);
    soup.faces.emplace_back(ids, ids + n);
  }
  return soup;
}

// The surface's box, for the run limits' estimate (as shape_bounds gives a case's meshes).
mps::Bounds bounds_of(const mps::geometry::TriangleSoup& soup, const std::string& where) {
  mps::Bounds b;
  b.where = where;
  if (soup.points.empty()) return b;
  b.min = b.max = soup.points.front();
  for (const auto& x : soup.points) {
    b.min = b.min.cwiseMin(x);
    b.max = b.max.cwiseMax(x);
  }
  return b;
}

}  // namespace

vtkStandardNewMacro(vtkMPSParticleLayers);

vtkMPSParticleLayers::vtkMPSParticleLayers() = default;
vtkMPSParticleLayers::~vtkMPSParticleLayers() = default;

int vtkMPSParticleLayers::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMPSParticleLayers::RequestData(vtkInformation*, vtkInformationVector** inputs,
                                      vtkInformationVector* outputs) {
  vtkPolyData* input = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputs);
  output->Initialize();
  if (!input) return 1;
  try {
    mps::CaseSpec spec;  // what `mps particles` builds: l0, 3D, one solid, nothing else
    spec.l0 = this->L0;
    spec.dimension = 3;
    std::vector<mps::geometry::SurfaceSolid> solids(1);
    auto& solid = solids.front();
    solid.soup = triangle_soup(input);
    solid.name = "MPSParticleLayers input";
    solid.repair = this->Repair != 0;
    solid.wall_layers = this->WallLayers;
    solid.dummy_layers = this->DummyLayers;
    // The limits of `mps run` (the default ones: a tiny L0 would otherwise fill the memory).
    mps::check_run_limits(spec, solid.name, {bounds_of(solid.soup, solid.name)});
    const mps::geometry::Scene scene = mps::geometry::build_scene(spec, solids);
    for (const auto& w : scene.warnings) vtkWarningMacro(<< w);
    output->ShallowCopy(mpsParticlePolyData(scene.particles, scene.normal));
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    output->Initialize();
  }
  return 1;
}

void vtkMPSParticleLayers::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "L0: " << this->L0 << "\n";
  os << indent << "WallLayers: " << this->WallLayers << "\n";
  os << indent << "DummyLayers: " << this->DummyLayers << "\n";
  os << indent << "Repair: " << this->Repair << "\n";
}
