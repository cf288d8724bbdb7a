/**
 * @class vtkMPSWallPressureProbe
 * @brief Wall pressure at named points of an MPS particles output.
 *
 * Input: the particles polydata of vtkMPSSimulation (points, `type`, `pressure`).
 * Output: one vertex per probe at its point, with `pressure` (the wall particle,
 * type 1, nearest the point) and, when SensorRadius > 0, `pressure_sensor` (what
 * a flush sensor face of that radius across the wall's normal reads: the face is
 * sampled evenly, each sample taking its nearest wall particle), and `probe_name`. These are the conventions of probes.csv: the values come from
 * mps::ProbeSet, the core's own probe. Time is forwarded (the default pipeline
 * copies TIME_STEPS and the data time), so PlotDataOverTime gives the history.
 */
#ifndef vtkMPSWallPressureProbe_h
#define vtkMPSWallPressureProbe_h

#include <string>
#include <vector>

#include "mpsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MPSFILTERS_EXPORT vtkMPSWallPressureProbe : public vtkPolyDataAlgorithm {
 public:
  static vtkMPSWallPressureProbe* New();
  vtkTypeMacro(vtkMPSWallPressureProbe, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A probe as "name x y z [nx ny nz]": its point (z = 0 in 2D cases) and, needed
  /// with a sensor radius, the wall's normal there (the face lies across it).
  void AddProbe(const char* definition);
  void ClearProbes();

  /// Radius [m] of the sensor face; 0 (default): no `pressure_sensor` array.
  vtkSetClampMacro(SensorRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SensorRadius, double);

 protected:
  vtkMPSWallPressureProbe();
  ~vtkMPSWallPressureProbe() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

 private:
  vtkMPSWallPressureProbe(const vtkMPSWallPressureProbe&) = delete;
  void operator=(const vtkMPSWallPressureProbe&) = delete;

  std::vector<std::string> Probes;
  double SensorRadius = 0.0;
};

#endif
