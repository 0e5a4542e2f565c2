// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMFloodState.h
 * @brief Private: what vtkMGMFlood keeps from one execution to the next (the mesh's
 * cache) and computes in one (a run), for its source files.
 */
#ifndef vtkMGMFloodState_h
#define vtkMGMFloodState_h

#include "vtkMGMFlood.h"

#include "MGMCellGraph.h"
#include "MGMTopologicalFlood.h"
#include "vtkMGMMeshTopology.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"
#include "vtkMGMRootFinder.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

/// What depends on the mesh alone, kept while the mesh is the same and unchanged (its
/// MTime): changing the particles or any other setting floods again without them.
struct vtkMGMFlood::MeshCache
{
  vtkUnstructuredGrid* Mesh = nullptr;
  vtkMTimeType MeshTime = 0;
  std::vector<double> Points;
  mgm::vtk::MeshTopology Topology;
  int GraphNodeDimension = -1, GraphArcDimension = -1; ///< of Graph; -1: none
  mgm::Graph Graph;
  std::unique_ptr<mgm::vtk::RootFinder> Roots[2]; ///< for vertex nodes, for volume nodes
  mgm::vtk::PieceVertices Piece;                  ///< of a split mesh: global ids, shared vertices
  std::string PieceProblem;                       ///< why Piece could not be read (empty: it was)
  bool SharedKnown = false;                       ///< Piece.Shared found for this mesh
  mgm::vtk::NumberedMesh Numbered;                ///< a split mesh that came without global ids
};

/// What one execution computes, from the inputs to the output arrays.
struct vtkMGMFlood::Run
{
  mgm::vtk::Particles Particles;
  const std::vector<double>* Points = nullptr;      ///< the mesh's, in the cache
  const mgm::vtk::MeshTopology* Topology = nullptr; ///< in the cache
  bool VertexNodes = true, Topological = false;
  const std::vector<double>* Nodes = nullptr; ///< the points, or the cells' centroids
  std::size_t NumberOfNodes = 0;
  int K = 0;
  /// The output arrays, a tuple per node: the flood writes into them, and when every
  /// tuple of the mesh is a node they are the output's (no copy)
  vtkSmartPointer<vtkIdTypeArray> IdArray;
  vtkSmartPointer<vtkDoubleArray> WeightArray;
  std::int64_t* Ids = nullptr;       ///< K particle indices per node, -1 padded (in IdArray)
  double* Weights = nullptr;         ///< in WeightArray
  const mgm::Graph* Graph = nullptr; ///< in the cache; topological only
  mgm::FloodCosts Costs;
  std::vector<double> ArcValues; ///< hybrid with an arc array: its value per node
  std::vector<std::vector<mgm::FloodRoot>> Roots;

  /// For volume nodes of a split mesh: what the pieces trade, for this run's graph and costs.
  mgm::vtk::PieceVolumes VolumesOfPiece(int arcDimension, bool hybrid) const
  {
    mgm::vtk::PieceVolumes volumes;
    volumes.Cells = &this->Topology->Cells;
    volumes.ArcDimension = arcDimension;
    volumes.Centroids = this->Nodes;
    volumes.ArcValues = this->ArcValues.empty() ? nullptr : &this->ArcValues;
    volumes.ArcLengths = hybrid && this->ArcValues.empty();
    return volumes;
  }
};

#endif
