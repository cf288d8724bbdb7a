vtk_module_add_module(MPS::Filters
  SOURCES mpsParticlePolyData.cxx mpsRunOutput.cxx
  HEADERS mpsParticlePolyData.h mpsRunOutput.h)
vtk_module_link(MPS::Filters PUBLIC mps_core)
