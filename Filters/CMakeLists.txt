# The algorithms (Core/, plain C++17 + OpenMP, no VTK) and their thin VTK wrappers.
set(classes
  vtkMGMFilter
  vtkMGMFlood
  vtkMGMMotionMap
  vtkMGMParticleReader
  vtkMGMTetrahedralize)

set(core_sources
  Core/MGMGeometricFlood.cxx
  Core/MGMMotionCSV.cxx
  Core/MGMMotionMapping.cxx
  Core/MGMSelection.cxx
  Core/MGMSurfaceRepair.cxx
  Core/MGMTetrahedralization.cxx)

vtk_module_add_module(MGM::Filters
  CLASSES ${classes}
  SOURCES ${core_sources} vtkMGMPipelineHelpers.cxx
  PRIVATE_HEADERS vtkMGMPipelineHelpers.h)

vtk_module_include(MGM::Filters PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
vtk_module_link(MGM::Filters PRIVATE MGM::CoreDependencies)
