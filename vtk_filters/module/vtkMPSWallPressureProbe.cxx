#include "vtkMPSWallPressureProbe.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <limits>
#include <sstream>
#include <stdexcept>

#include "mpsPolyDataParticles.h"
#include "probes/probe_kinds.hpp"
#include "probes/probes.hpp"

namespace {

// What the filter's properties say about every probe: their kind and that kind's settings.
struct ProbeSettings {
  mps::ProbeKind kind;
  double sensor_radius;
  double l0;
  mps::Vec3 up;
};

mps::ProbeSpec parse_probe(const std::string& definition, const ProbeSettings& settings) {
  std::istringstream in(definition);
  mps::ProbeSpec spec;
  spec.kind = settings.kind;
  spec.up = settings.up;
  spec.spacing = settings.l0;
  in >> spec.name >> spec.position[0] >> spec.position[1] >> spec.position[2];
  if (!in) throw std::runtime_error("probe '" + definition + "': expected \"name x y z [nx ny nz]\"");
  if (settings.kind != mps::ProbeKind::wall_pressure) return spec;
  spec.sensor_radius = settings.sensor_radius;
  in >> spec.normal[0] >> spec.normal[1] >> spec.normal[2];
  if (spec.sensor_radius > 0.0 && !(in && spec.normal.norm() > 0.0)) {
    throw std::runtime_error("probe '" + definition + "': a sensor radius needs the wall's normal (name x y z nx ny nz)");
  }
  return spec;
}

vtkSmartPointer<vtkDoubleArray> named_values(const char* name, vtkIdType n) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(n);
  return array;
}

// One vertex per probe at its point, carrying what ProbeSet::read gives in its columns' order
// (wall_pressure: the nearest wall particle's pressure, then the sensor mean if any; water_height:
// the height).
void fill_output(const std::vector<mps::ProbeSpec>& specs, const std::vector<double>& values, vtkPolyData* output) {
  const auto n = static_cast<vtkIdType>(specs.size());
  const bool height = n > 0 && specs.front().kind == mps::ProbeKind::water_height;
  const bool sensor = n > 0 && specs.front().sensor_radius > 0.0;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("probe_name");
  auto reading = named_values(height ? "water_height" : "pressure", n);
  auto sensor_pressure = named_values("pressure_sensor", n);
  std::size_t k = 0;
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& x = specs[i].position;
    vertices->InsertNextCell(1, &i);
    points->InsertNextPoint(x[0], x[1], x[2]);
    names->InsertNextValue(specs[i].name);
    reading->SetValue(i, values[k++]);
    if (sensor) sensor_pressure->SetValue(i, values[k++]);
  }
  output->SetPoints(points);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(reading);
  if (sensor) output->GetPointData()->AddArray(sensor_pressure);
  output->GetPointData()->AddArray(names);
  output->GetPointData()->SetActiveScalars(reading->GetName());
}

// The filter's settings for this input: the vertical defaults to against the case reader's default
// gravity of the input's dimension.
ProbeSettings settings_for(const std::string& kind, double sensor_radius, double l0, const double up[3],
                           const mps::Particles& particles) {
  const mps::ProbeKindEntry* entry = mps::find_probe_kind(kind);
  if (!entry) {
    std::string valid;
    for (const auto& name : mps::probe_kind_names()) valid += (valid.empty() ? "" : ", ") + name;
    throw std::runtime_error("Kind '" + kind + "': unknown (valid: " + valid + ")");
  }
  ProbeSettings settings{entry->kind, sensor_radius, l0, mps::Vec3(up[0], up[1], up[2])};
  if (settings.kind != mps::ProbeKind::water_height) return settings;
  if (!(l0 > 0.0)) throw std::runtime_error("L0 is " + std::to_string(l0) + ": a water_height probe needs the case's l0 (> 0)");
  if (settings.up.norm() > 0.0) {
    settings.up.normalize();
  } else {
    settings.up = particles.dimension == 3 ? mps::Vec3::UnitZ() : mps::Vec3::UnitY();
  }
  return settings;
}

}  // namespace

vtkStandardNewMacro(vtkMPSWallPressureProbe);

vtkMPSWallPressureProbe::vtkMPSWallPressureProbe() = default;
vtkMPSWallPressureProbe::~vtkMPSWallPressureProbe() = default;

void vtkMPSWallPressureProbe::AddProbe(const char* definition) {
  this->Probes.emplace_back(definition ? definition : "");
  this->Modified();
}

void vtkMPSWallPressureProbe::ClearProbes() {
  if (this->Probes.empty()) return;
  this->Probes.clear();
  this->Modified();
}

void vtkMPSWallPressureProbe::SetKind(const char* name) {
  const std::string kind = name ? name : "";
  if (kind == this->Kind) return;
  this->Kind = kind;
  this->Modified();
}

vtkStringArray* vtkMPSWallPressureProbe::GetProbeKindNames() {
  if (!this->KindNames) {
    this->KindNames = vtkSmartPointer<vtkStringArray>::New();
    for (const auto& name : mps::probe_kind_names()) this->KindNames->InsertNextValue(name);
  }
  return this->KindNames;
}

int vtkMPSWallPressureProbe::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkMPSWallPressureProbe::RequestData(vtkInformation*, vtkInformationVector** inputs,
                                         vtkInformationVector* outputs) {
  vtkPointSet* input = vtkPointSet::GetData(inputs[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputs);
  if (!input || input->GetNumberOfPoints() == 0) return 1;  // nothing upstream (e.g. bad case): empty
  try {
    const mps::Particles particles = mpsPolyDataParticles(input);
    const ProbeSettings settings = settings_for(this->Kind, this->SensorRadius, this->L0, this->Up, particles);
    std::vector<mps::ProbeSpec> specs;
    for (const auto& definition : this->Probes) specs.push_back(parse_probe(definition, settings));
    // Built for every frame: cheap next to a solver step, and right for any input.
    // Any distance: the input's l0 is not known here (a case's probes are checked when its run is built).
    const mps::ProbeSet probes(specs, particles, std::numeric_limits<double>::infinity());
    fill_output(specs, probes.read(particles), output);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return 1;
  }
  if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP())) {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
                                  input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  }
  return 1;
}

void vtkMPSWallPressureProbe::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& p : this->Probes) os << indent << "Probe: " << p << "\n";
  os << indent << "Kind: " << this->Kind << "\n";
  os << indent << "SensorRadius: " << this->SensorRadius << "\n";
  os << indent << "L0: " << this->L0 << "\n";
  os << indent << "Up: " << this->Up[0] << " " << this->Up[1] << " " << this->Up[2] << "\n";
}
