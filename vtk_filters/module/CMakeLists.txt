# MPS::Filters: the VTK face of core/. The vtk* classes are pipeline algorithms
# (wrapped for ParaView and Python); the mps* helpers are plain C++ adapters.
vtk_module_add_module(MPS::Filters
  CLASSES vtkMPSParticleLayers vtkMPSSimulation vtkMPSWallPressureProbe
  SOURCES mpsCaseLoader.cxx mpsParticlePolyData.cxx mpsPolyDataParticles.cxx mpsRunOutput.cxx
          mpsSimulationSettings.cxx
  NOWRAP_HEADERS mpsCaseLoader.h mpsParticlePolyData.h mpsPolyDataParticles.h mpsRunOutput.h
                 mpsSimulationSettings.h)
vtk_module_link(MPS::Filters PUBLIC mps_core PRIVATE mps_geometry)
