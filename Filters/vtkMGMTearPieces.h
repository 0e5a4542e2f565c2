// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMTearPieces.h
 * @brief The tear of a mesh split over processes (paper 4.3 under MPI): the pieces
 * gathered into the whole mesh on every process, torn there as on one process (the same
 * steps everywhere: the tear is deterministic), and each process keeps the cells whose
 * source cell it held.
 *
 * A tear cuts across the pieces' borders and numbers the fragments of the whole mesh; on
 * the gathered mesh it is the one-process tear itself. Every process holds the whole
 * mesh while it tears (the cost of exactness; a distributed tear would trade the cut
 * regions instead); later steps trade only the moved points (RefreshWhole). The points shared by
 * the pieces are merged by their global ids; the output's points keep theirs, and each point a tear
 * adds (on an edge, or a copy) gets a new one after the largest, the same on every
 * process that holds it.
 */
#ifndef vtkMGMTearPieces_h
#define vtkMGMTearPieces_h

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <string>
#include <utility>
#include <vector>

class vtkFieldData;
class vtkMultiProcessController;
class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
/// What a piece was made of when gathered: its cells and arrays (by object and time), and
/// a copy of its field data; all but the moving parts (points, MGM_Displacement).
struct PieceLayout
{
  vtkIdType Points = -1, Cells = -1;
  std::vector<std::pair<const void*, vtkMTimeType>> Parts;
  vtkSmartPointer<vtkFieldData> Fields;

  static PieceLayout Of(vtkUnstructuredGrid* piece);
  /// True when `piece` has the same parts, unchanged, and field data of equal values.
  bool Same(vtkUnstructuredGrid* piece) const;
};

/// The whole mesh gathered on every process, and where its cells came from.
struct GatheredMesh
{
  vtkSmartPointer<vtkUnstructuredGrid> Whole;
  std::vector<int> Origins;        ///< per cell of Whole: its process
  std::vector<long long> PointIds; ///< per point of Whole: its global id
  /// per process: (its point, Whole's point) for the points Whole took from it
  std::vector<std::vector<std::pair<vtkIdType, vtkIdType>>> Placed;
  PieceLayout Layout; ///< of this process's piece
};

/**
 * Collective: the pieces on every process as one mesh: points merged by their global
 * ids (point data GlobalIds), in ascending order of them; cells in ascending order of
 * their global ids (cell data GlobalIds; else by process, then index), ghost cells left
 * out (each is another piece's own cell), with the point and
 * cell data of the piece they come from and the field data of the first piece that has
 * any. Returns the message of a piece without global point ids (the same on all), or empty.
 */
std::string GatherWhole(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* piece,
  GatheredMesh& gathered);

/**
 * Collective: after GatherWhole of the same pieces, when only their points and
 * MGM_Displacement changed on every process (the steps of a walk through time: the
 * mesh is static), Whole's points and displacements from the pieces', 6 doubles a point
 * traded, not the whole mesh. Returns false, changing nothing, when a piece changed
 * otherwise: then GatherWhole again.
 */
bool RefreshWhole(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* piece,
  GatheredMesh& gathered);

/**
 * Local: of the torn whole mesh `torn` (whose cell data MGM_SourceCellId indexes the
 * gathered mesh), the cells whose source cell came from this process, with their points
 * into `piece`: their point data GlobalIds the gathered points' (a point a tear added: a
 * new id after the largest, the same on every process), and the field data.
 */
void KeepOwnCells(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* torn,
  const GatheredMesh& gathered,
  vtkUnstructuredGrid* piece);
} // namespace vtk
} // namespace mgm

#endif
