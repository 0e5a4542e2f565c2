// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMMeshTopology.h
 * @brief Private: a vtkUnstructuredGrid's volumetric cells as the core's VolumeCells.
 *
 * Every volumetric cell is described by its faces (point ids in order around each face):
 * standard types through a face table read once per cell type from VTK's own cell
 * classes, polyhedra through their face stream. Built once per execution, before any
 * loop of the core.
 */
#ifndef vtkMGMMeshTopology_h
#define vtkMGMMeshTopology_h

#include "MGMCellGraph.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
struct MeshTopology
{
  VolumeCells Cells;
  std::vector<std::int64_t> CellIds; ///< mesh cell id of each volumetric cell

  /// xyz per volumetric cell, the mean of its distinct points: computed at the first call
  /// after an extraction, from the mesh's `points` (only volume nodes stand at them).
  const std::vector<double>& Centroids(const std::vector<double>& points);

  std::vector<double> CentroidValues; ///< Centroids' storage, reused
  bool CentroidsKnown = false;        ///< false after each extraction
};

/// The volumetric cells of `mesh` (cells of another dimension are left out), into
/// `topology` (its storage reused: a new mesh of the same size allocates nothing). Throws
/// mgm::Error naming a cell whose number of points does not match its type, or a
/// polyhedron whose face stream is broken; point ids are checked by CheckVolumetricMesh.
void ExtractMeshTopology(vtkUnstructuredGrid* mesh, MeshTopology& topology);

/// A one-component node array into `values`: point data for vertex nodes
/// (`nodeDimension` 0), cell data for volume nodes (3), in `topology`'s order of the
/// volumes. Empty, or the message that says what is wrong.
std::string ReadNodeArray(vtkUnstructuredGrid* mesh,
  const char* name,
  int nodeDimension,
  const MeshTopology& topology,
  std::vector<double>& values);
} // namespace vtk
} // namespace mgm

#endif
