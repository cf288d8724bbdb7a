/**
 * @class vtkMPSSimulation
 * @brief A time-aware source that runs an MPS case and outputs its particles.
 *
 * RequestInformation opens the case (mpsLoadCase, the code path of `mps run`) and
 * reports its output times (Simulation::output_times: the simulated time of each
 * frame, the pvd's of `mps run`) as TIME_STEPS / TIME_RANGE. RequestData snaps the
 * requested UPDATE_TIME_STEP to the last output time not after it, advances the
 * solver there through every output time on the way (as `mps run` does: adaptive
 * steps land on each one) and outputs one vertex per particle
 * (mpsParticlePolyData), with the steps taken as the field array `steps`.
 *
 * A later time continues from the cached simulation; an earlier time restores the
 * in-memory checkpoint (mps::SimulationState) of the latest output time not after
 * it and steps on from there, which repeats the frame bit for bit; checkpoints are
 * kept at every output time reached (up to 512 MiB of particles). A changed
 * property builds a new simulation. Progress goes to UpdateProgress.
 * Bad input (mps::InputError) and a failed run (mps::SimulationFailure, a pressure
 * solve that missed its tolerance included) are reported with vtkErrorMacro and give
 * an empty output; with solver.linear_solver.on_unconverged = "warn" such solves are
 * reported with vtkWarningMacro and the frame is given.
 *
 * Every property is turned into the `mps run --set` override it stands for
 * (mpsSimulationSettings); a value of 0 or "(case)" keeps the case's own.
 */
#ifndef vtkMPSSimulation_h
#define vtkMPSSimulation_h

#include <memory>
#include <string>

#include "mpsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkStringArray;

class MPSFILTERS_EXPORT vtkMPSSimulation : public vtkPolyDataAlgorithm {
 public:
  static vtkMPSSimulation* New();
  vtkTypeMacro(vtkMPSSimulation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The case file (JSON). Required.
  void SetCaseFile(const char* path);
  const char* GetCaseFile() const;
  /// A preset name (`mps list`); "" or "(case)" keeps the case's.
  void SetPreset(const char* name);
  const char* GetPreset() const;

  /// A model of the catalogue: `category` as `mps list` names it (kernel, ..., wall_pressure), `name`
  /// one of its models; "" or "(case)" keeps the case's. The plugin's drop-downs (Kernel, ...,
  /// WallPressure) call it with their category (vtk_filters/plugin/model_choice_properties.cxx).
  void SetChoice(const char* category, const char* name);
  /// The valid entries of the Preset drop-down: "(case)" then the presets' names.
  vtkStringArray* GetPresetNames();

  /// Particle spacing l0 [m], time step dt [s] (with AdaptiveTimeStep, the largest: time.adaptive.max_dt),
  /// end time [s]; <= 0 keeps the case's.
  void SetL0(double value);
  void SetDt(double value);
  void SetEndTime(double value);
  double GetL0() const;
  double GetDt() const;
  double GetEndTime() const;

  /// On: time.adaptive, each step's dt from CourantNumber at the fastest particle, within
  /// Dt (its max_dt; 0: the case's) and the viscous and acoustic bounds, landing on the
  /// output times. Off (default): the case's own time stepping.
  void SetAdaptiveTimeStep(bool on);
  bool GetAdaptiveTimeStep() const;
  /// The Courant number of the adaptive steps, 0 < C <= 1 (the case reader refuses others).
  void SetCourantNumber(double value);
  double GetCourantNumber() const;

  /// Any other "dotted.key=value" override of the case, as `mps run --set` takes it.
  void AddOverride(const char* assignment);
  void ClearOverrides();

 protected:
  vtkMPSSimulation();
  ~vtkMPSSimulation() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

 private:
  vtkMPSSimulation(const vtkMPSSimulation&) = delete;
  void operator=(const vtkMPSSimulation&) = delete;

  struct Internals;
  std::unique_ptr<Internals> State;
};

#endif
