// Particles of the core as vtkPolyData: one vertex per particle, with the
// point arrays of DESIGN.md (pressure, velocity, type, number_density,
// free_surface). The only place that knows both layouts.
#ifndef mpsParticlePolyData_h
#define mpsParticlePolyData_h

#include <vtkSmartPointer.h>

#include "mpsFiltersModule.h"
#include "particles.hpp"

class vtkPolyData;

MPSFILTERS_EXPORT vtkSmartPointer<vtkPolyData> mpsParticlePolyData(const mps::Particles& particles);

#endif
