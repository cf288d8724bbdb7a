// Particles of the core as vtkPolyData: one vertex per particle, with the
// point arrays of DESIGN.md (pressure, velocity, type, number_density,
// free_surface). The only place that knows both layouts.
#ifndef mpsParticlePolyData_h
#define mpsParticlePolyData_h

#include <vtkSmartPointer.h>

#include <vector>

#include "mpsFiltersModule.h"
#include "model/particles.hpp"

class vtkPolyData;

MPSFILTERS_EXPORT vtkSmartPointer<vtkPolyData> mpsParticlePolyData(const mps::Particles& particles);

// The particles with their outward wall normals as the `normal` point array:
// what `mps particles` writes and vtkMPSParticleLayers outputs.
MPSFILTERS_EXPORT vtkSmartPointer<vtkPolyData> mpsParticlePolyData(const mps::Particles& particles,
                                                                   const std::vector<mps::Vec3>& normals);

#endif
