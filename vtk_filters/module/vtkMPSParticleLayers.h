/**
 * @class vtkMPSParticleLayers
 * @brief The wall and dummy particle layers of a closed surface, as `mps particles` writes them.
 *
 * Input: any vtkPolyData surface bounding a solid (polygons and strips are
 * triangulated by vtkTriangleFilter; vertices and lines are ignored), in case
 * coordinates. Output: one vertex per particle on the case lattice (points at
 * (i + 1/2) L0), with `type` (1 wall: depth [0, WallLayers L0) inside the
 * surface; 2 dummy: the next DummyLayers L0) and `normal` (outward, of the
 * nearest face), plus the other particle arrays of mpsParticlePolyData.
 * The particles come from mps::geometry::build_scene, the function behind
 * `mps particles GEOMETRY --l0 L0 --layers W,D`, so both give the same particles
 * for the same surface. An open or self-intersecting surface (without Repair) or
 * L0 <= 0 is reported with vtkErrorMacro (geometry's one-line message) and gives
 * an empty output; repairs made are reported with vtkWarningMacro.
 */
#ifndef vtkMPSParticleLayers_h
#define vtkMPSParticleLayers_h

#include "mpsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MPSFILTERS_EXPORT vtkMPSParticleLayers : public vtkPolyDataAlgorithm {
 public:
  static vtkMPSParticleLayers* New();
  vtkTypeMacro(vtkMPSParticleLayers, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Particle spacing l0 [m] of the case lattice; must be > 0 (default 0.01).
  vtkSetMacro(L0, double);
  vtkGetMacro(L0, double);

  /// Wall layers, 1-8 (default 2), as `mps particles --layers W,D`.
  vtkSetClampMacro(WallLayers, int, 1, 8);
  vtkGetMacro(WallLayers, int);

  /// Dummy layers below the wall layers, 0-8 (default 2).
  vtkSetClampMacro(DummyLayers, int, 0, 8);
  vtkGetMacro(DummyLayers, int);

  /// 1: mend holes and self-intersections with CGAL (a warning says what was
  /// done) instead of refusing the surface; 0 (default): refuse it.
  vtkSetMacro(Repair, vtkTypeBool);
  vtkGetMacro(Repair, vtkTypeBool);
  vtkBooleanMacro(Repair, vtkTypeBool);

 protected:
  vtkMPSParticleLayers();
  ~vtkMPSParticleLayers() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

 private:
  vtkMPSParticleLayers(const vtkMPSParticleLayers&) = delete;
  void operator=(const vtkMPSParticleLayers&) = delete;

  double L0 = 0.01;
  int WallLayers = 2;
  int DummyLayers = 2;
  vtkTypeBool Repair = 0;
};

#endif
