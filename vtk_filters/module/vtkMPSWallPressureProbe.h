/**
 * @class vtkMPSWallPressureProbe
 * @brief Probes of an MPS particles output at named points: wall pressure or water height.
 *
 * Input: the particles polydata of vtkMPSSimulation (points, `type`, `pressure`).
 * Output: one vertex per probe at its point, with `probe_name` and what its Kind reads:
 * - `wall_pressure` (default): `pressure` (the wall particle, type 1, nearest the point) and, when
 *   SensorRadius > 0, `pressure_sensor` (what a flush sensor face of that radius across the wall's
 *   normal reads: the face is sampled evenly, each sample taking its nearest wall particle);
 * - `water_height`: `water_height` [m], the free-surface height above the point along Up
 *   (mps::water_height: the fluid column standing within L0 of the gauge line, its top + L0/2;
 *   0 where no water stands). Needs L0, the case's particle spacing.
 * These are the conventions of probes.csv: the values come from mps::ProbeSet, the core's own probe.
 * Time is forwarded (the default pipeline copies TIME_STEPS and the data time), so PlotDataOverTime
 * gives the history.
 */
#ifndef vtkMPSWallPressureProbe_h
#define vtkMPSWallPressureProbe_h

#include <string>
#include <vector>

#include "mpsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"

class vtkStringArray;

class MPSFILTERS_EXPORT vtkMPSWallPressureProbe : public vtkPolyDataAlgorithm {
 public:
  static vtkMPSWallPressureProbe* New();
  vtkTypeMacro(vtkMPSWallPressureProbe, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A probe as "name x y z [nx ny nz]": its point (z = 0 in 2D cases) and, needed
  /// with a sensor radius, the wall's normal there (the face lies across it). A water
  /// height probe's point is the gauge's zero (normally on the floor).
  void AddProbe(const char* definition);
  void ClearProbes();

  /// What the probes read: a name of mps::probe_kinds() (GetProbeKindNames); default wall_pressure.
  void SetKind(const char* name);
  const char* GetKind() const { return this->Kind.c_str(); }
  vtkStringArray* GetProbeKindNames();

  /// Radius [m] of the sensor face (wall_pressure); 0 (default): no `pressure_sensor` array.
  vtkSetClampMacro(SensorRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SensorRadius, double);

  /// water_height: the case's particle spacing l0 [m] (the gauge's radius and gap); must be > 0.
  vtkSetClampMacro(L0, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(L0, double);

  /// water_height: the gauge's vertical (against gravity); (0, 0, 0), the default: against the
  /// case reader's default gravity, +y in 2D, +z in 3D.
  vtkSetVector3Macro(Up, double);
  vtkGetVector3Macro(Up, double);

 protected:
  vtkMPSWallPressureProbe();
  ~vtkMPSWallPressureProbe() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

 private:
  vtkMPSWallPressureProbe(const vtkMPSWallPressureProbe&) = delete;
  void operator=(const vtkMPSWallPressureProbe&) = delete;

  std::vector<std::string> Probes;
  std::string Kind = "wall_pressure";
  double SensorRadius = 0.0;
  double L0 = 0.0;
  double Up[3] = {0.0, 0.0, 0.0};
  vtkSmartPointer<vtkStringArray> KindNames;
};

#endif
