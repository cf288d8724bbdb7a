#include "vtkMPSSimulation.h"

#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>

#include "io/presets.hpp"
#include "mpsCaseLoader.h"
#include "mpsParticlePolyData.h"
#include "mpsSimulationSettings.h"

// In-memory checkpoints (mps::SimulationState, which core restores bit for bit)
// are kept at the output times reached, up to this many bytes of particles.
constexpr double kCheckpointBudgetBytes = 512.0 * 1024 * 1024;

struct vtkMPSSimulation::Internals {
  mpsSimulationSettings Settings;
  std::unique_ptr<mps::Simulation> Simulation;
  std::string SimulationKey;                           // the settings' key the simulation was built with
  std::map<double, mps::SimulationState> Checkpoints;  // by output time
  double At = 0.0;                                     // the output time the simulation is at
  vtkSmartPointer<vtkStringArray> PresetNames;

  // Builds the case again when the settings changed (or after a failure).
  void EnsureOpen() {
    if (this->Simulation && this->Settings.Key() == this->SimulationKey) return;
    this->Simulation.reset();
    this->SimulationKey.clear();
    this->Checkpoints.clear();
    mpsLoadedCase loaded = mpsLoadCase(this->Settings.Request());
    this->Simulation = std::move(loaded.Simulation);
    this->SimulationKey = this->Settings.Key();
    this->At = 0.0;
  }
  // Goes back (or skips ahead) to the latest checkpoint not after the output time
  // `target` when that is nearer than stepping on from where the simulation is.
  void ResumeNear(double target) {
    auto after = this->Checkpoints.upper_bound(target);
    if (after == this->Checkpoints.begin()) return;
    const auto& [time, state] = *std::prev(after);
    if (time > this->At || this->At > target) {
      this->Simulation->restore(state);
      this->At = time;
    }
  }
  // Steps to the output time `target` through each output time before it: adaptive steps
  // shorten the step before every output time (Simulation::advance_to), so the run that
  // `mps run` makes, and so its frames, are met only by stopping at each of them.
  void AdvanceTo(const std::vector<double>& times, double target, const std::function<void(double)>& progress) {
    const double from = this->At;
    const auto after_step = [&] { progress(std::min(1.0, (this->Simulation->time() - from) / (target - from))); };
    for (const double t : times) {
      if (t <= this->At || t > target) continue;
      this->Simulation->advance_to(t, after_step);
      this->At = t;
      this->KeepCheckpoint();
    }
  }
  void KeepCheckpoint() {
    const double bytes_each = 80.0 * static_cast<double>(this->Simulation->particles().size());
    if (bytes_each * static_cast<double>(this->Checkpoints.size() + 1) > kCheckpointBudgetBytes) return;
    this->Checkpoints.emplace(this->At, this->Simulation->state());
  }
};

namespace {

// The last output time not after t (ParaView may ask for any time in the range).
double snap_to_output_time(const std::vector<double>& times, double t) {
  const double tolerance = 1e-9 * std::max(1.0, std::abs(t));
  auto after = std::upper_bound(times.begin(), times.end(), t + tolerance);
  return after == times.begin() ? times.front() : *(after - 1);
}

}  // namespace

vtkStandardNewMacro(vtkMPSSimulation);

vtkMPSSimulation::vtkMPSSimulation() : State(std::make_unique<Internals>()) { this->SetNumberOfInputPorts(0); }

vtkMPSSimulation::~vtkMPSSimulation() = default;

namespace {
// Setters of the settings: a change, and only a change, marks the source modified
// (the pipeline then asks again; an unchanged key keeps the cached simulation).
template <typename T>
void set_if_changed(T& field, const T& value, vtkObject* owner) {
  if (field == value) return;
  field = value;
  owner->Modified();
}
std::string text(const char* value) { return value ? value : ""; }
}  // namespace

void vtkMPSSimulation::SetCaseFile(const char* path) { set_if_changed(this->State->Settings.CaseFile, text(path), this); }
const char* vtkMPSSimulation::GetCaseFile() const { return this->State->Settings.CaseFile.c_str(); }
void vtkMPSSimulation::SetPreset(const char* name) { set_if_changed(this->State->Settings.Preset, text(name), this); }
const char* vtkMPSSimulation::GetPreset() const { return this->State->Settings.Preset.c_str(); }

void vtkMPSSimulation::SetChoice(const char* category, const char* name) {
  set_if_changed(this->State->Settings.Choices[text(category)], text(name), this);
}

vtkStringArray* vtkMPSSimulation::GetPresetNames() {
  auto& names = this->State->PresetNames;
  if (!names) {
    names = vtkSmartPointer<vtkStringArray>::New();
    names->InsertNextValue(mpsKeepCaseChoice);
    for (const auto& preset : mps::presets()) names->InsertNextValue(preset.name);
  }
  return names;
}

void vtkMPSSimulation::SetL0(double value) { set_if_changed(this->State->Settings.L0, value, this); }
void vtkMPSSimulation::SetDt(double value) { set_if_changed(this->State->Settings.Dt, value, this); }
void vtkMPSSimulation::SetEndTime(double value) { set_if_changed(this->State->Settings.EndTime, value, this); }
double vtkMPSSimulation::GetL0() const { return this->State->Settings.L0; }
double vtkMPSSimulation::GetDt() const { return this->State->Settings.Dt; }
double vtkMPSSimulation::GetEndTime() const { return this->State->Settings.EndTime; }
void vtkMPSSimulation::SetAdaptiveTimeStep(bool on) { set_if_changed(this->State->Settings.Adaptive, on, this); }
bool vtkMPSSimulation::GetAdaptiveTimeStep() const { return this->State->Settings.Adaptive; }
void vtkMPSSimulation::SetCourantNumber(double value) { set_if_changed(this->State->Settings.Courant, value, this); }
double vtkMPSSimulation::GetCourantNumber() const { return this->State->Settings.Courant; }

void vtkMPSSimulation::AddOverride(const char* assignment) {
  this->State->Settings.Overrides.emplace_back(assignment ? assignment : "");
  this->Modified();
}

void vtkMPSSimulation::ClearOverrides() {
  if (this->State->Settings.Overrides.empty()) return;
  this->State->Settings.Overrides.clear();
  this->Modified();
}

int vtkMPSSimulation::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputs) {
  vtkInformation* info = outputs->GetInformationObject(0);
  info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  try {
    this->State->EnsureOpen();
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 1;  // no time steps; RequestData gives an empty output
  }
  const std::vector<double> times = this->State->Simulation->output_times();
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = {times.front(), times.back()};
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkMPSSimulation::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputs) {
  vtkInformation* info = outputs->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(info);
  Internals& state = *this->State;
  try {
    state.EnsureOpen();
    const std::vector<double> times = state.Simulation->output_times();
    const double asked = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
                             ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
                             : times.front();
    const double target = snap_to_output_time(times, asked);
    if (state.Checkpoints.empty()) state.KeepCheckpoint();  // step 0: every earlier time can go back here
    state.ResumeNear(target);
    state.AdvanceTo(times, target, [this](double done) { this->UpdateProgress(done); });
    const mps::Simulation& simulation = *state.Simulation;
    output->ShallowCopy(mpsParticlePolyData(simulation.particles()));
    // The steps taken to this frame (summary.json's "steps" of a run that ends here).
    auto steps = vtkSmartPointer<vtkIdTypeArray>::New();
    steps->SetName("steps");
    steps->InsertNextValue(simulation.steps());
    output->GetFieldData()->AddArray(steps);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), simulation.time());  // == target (output_times)
    // A stop is a SimulationFailure (below); on_unconverged = "warn" goes on and says so.
    if (const std::string solves = simulation.unconverged_solves_warning(); !solves.empty()) {
      vtkWarningMacro(<< solves << " (up to t = " << simulation.time() << " s)");
    }
    if (const std::string collisions = simulation.unsettled_collisions_warning(); !collisions.empty()) {
      vtkWarningMacro(<< collisions << " (up to t = " << simulation.time() << " s)");
    }
  } catch (const std::exception& e) {
    // mps::InputError (bad case) or mps::SimulationFailure (the run blew up): report, output nothing.
    vtkErrorMacro(<< e.what());
    state.Simulation.reset();
    output->Initialize();
  }
  return 1;
}

void vtkMPSSimulation::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  const mps::CaseRequest request = this->State->Settings.Request();
  os << indent << "CaseFile: " << request.path << "\n" << indent << "Preset: " << request.preset << "\n";
  for (const auto& o : request.overrides) os << indent << "--set " << o << "\n";
}
