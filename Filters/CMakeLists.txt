# The algorithms (Core/, plain C++17 + OpenMP, no VTK) and their thin VTK wrappers.

# Core: a static library of its own so the unit tests link the very same code.
include("${CMAKE_CURRENT_SOURCE_DIR}/Core/Sources.cmake")
list(TRANSFORM MGM_CORE_SOURCES PREPEND "Core/")
add_library(MGMCore STATIC ${MGM_CORE_SOURCES})
add_library(MGM::Core ALIAS MGMCore)
set_target_properties(MGMCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(MGMCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
target_link_libraries(MGMCore PRIVATE MGM::CoreDependencies PUBLIC OpenMP::OpenMP_CXX)
# the links' forces and the mappings' product, four at a time, give the one-at-a-time
# bits: no fused multiply-adds
set_source_files_properties(Core/MGMLinkForces.cxx Core/MGMApplyMapping.cxx
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
install(TARGETS MGMCore MGMCoreDependencies EXPORT MGM ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

vtk_module_add_module(MGM::Filters
  CLASSES
    vtkMGMExecutive
    vtkMGMFilter
    vtkMGMFlood
    vtkMGMGaussianKernel
    vtkMGMInverseMultiquadricKernel
    vtkMGMInverseQuadraticKernel
    vtkMGMKernel
    vtkMGMMapping
    vtkMGMMassInteractionSource
    vtkMGMMotionMap
    vtkMGMMultiquadricKernel
    vtkMGMParticleReader
    vtkMGMParticleWriter
    vtkMGMPresets
    vtkMGMShiftedLogKernel
    vtkMGMStage
    vtkMGMSkin
    vtkMGMTear
    vtkMGMTetrahedralize
    vtkMGMThinPlateSplineKernel
  SOURCES vtkMGMEnclosingVolume.cxx vtkMGMFloodAcrossPieces.cxx vtkMGMFloodRoots.cxx vtkMGMPieces.cxx vtkMGMMeshTopology.cxx vtkMGMRootFinder.cxx vtkMGMPipelineHelpers.cxx vtkMGMTearInput.cxx vtkMGMTearOutput.cxx vtkMGMSkinCut.cxx vtkMGMSkinHelpers.cxx vtkMGMSkinInnerCracks.cxx vtkMGMTearPieces.cxx vtkMGMTimeSteps.cxx
  PRIVATE_HEADERS vtkMGMEnclosingVolume.h vtkMGMPieces.h vtkMGMMeshTopology.h vtkMGMRootFinder.h vtkMGMPipelineHelpers.h vtkMGMTearInput.h vtkMGMTearOutput.h vtkMGMSkinState.h vtkMGMTearPieces.h)
vtk_module_include(MGM::Filters PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
vtk_module_link(MGM::Filters PRIVATE MGM::Core)
