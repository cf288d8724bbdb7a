// The inverse of mpsParticlePolyData: a particles polydata (points, `type`,
// `pressure`) read back into mps::Particles, so that filters downstream of the
// source can hand them to the core (e.g. mps::ProbeSet). Arrays it does not
// need are left at zero.
#ifndef mpsPolyDataParticles_h
#define mpsPolyDataParticles_h

#include "mpsFiltersModule.h"
#include "model/particles.hpp"

class vtkPointSet;

// Throws std::runtime_error naming the missing array.
MPSFILTERS_EXPORT mps::Particles mpsPolyDataParticles(vtkPointSet* input);

#endif
