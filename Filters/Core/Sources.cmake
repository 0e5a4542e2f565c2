# SPDX-License-Identifier: GPL-3.0-or-later
# The core's sources (no VTK), relative to this folder: the MGMCore library
# (Filters/CMakeLists.txt) and the fuzz build (Testing/Fuzz) take them from here.
set(MGM_CORE_SOURCES
  MGMApplyMapping.cxx
  MGMCellGraph.cxx
  MGMCellSplit.cxx
  MGMGeometricFlood.cxx
  MGMInterpolation.cxx
  MGMLinkForces.cxx
  MGMMassContact.cxx
  MGMMassInteraction.cxx
  MGMMassNetworkFile.cxx
  MGMMassNetworks.cxx
  MGMMotionMap.cxx
  MGMMotionCSV.cxx
  MGMNearestParticles.cxx
  MGMNonPlanar.cxx
  MGMFilter.cxx
  MGMFloodAcrossPieces.cxx
  MGMShapeMatching.cxx
  MGMSkin.cxx
  MGMSkinCut.cxx
  MGMStageRecord.cxx
  MGMSurfaceRepair.cxx
  MGMTear.cxx
  MGMTearCut.cxx
  MGMTearEvents.cxx
  MGMTearFrontier.cxx
  MGMTearPieces.cxx
  MGMTearRegion.cxx
  MGMTearSeparation.cxx
  MGMTearTimeline.cxx
  MGMTetrahedralization.cxx
  MGMTopologicalFlood.cxx
  MGMUnsew.cxx
  MGMValidation.cxx
  MGMVolumeCells.cxx)
