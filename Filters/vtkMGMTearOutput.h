// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMTearOutput.h
 * @brief Private: vtkMGMTear's outputs from the core's TearTimeline.
 *
 * The torn mesh (the input cells with the ids the tears gave them, new cells as
 * tetrahedra or polyhedra, the input's point and cell data carried from the source point
 * and cell, the association, MGM_Displacement, MGM_SourcePointId, MGM_SourceCellId,
 * MGM_Fragment, the event log) and the fragments' surfaces. The cells are rebuilt only
 * when the timeline's topology changed.
 */
#ifndef vtkMGMTearOutput_h
#define vtkMGMTearOutput_h

#include "MGMTearTimeline.h"
#include "vtkCellData.h"
#include "vtkMGMMeshTopology.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <tuple>
#include <utility>
#include <vector>

class vtkCellArray;
class vtkDoubleArray;
class vtkIdTypeArray;
class vtkMultiProcessController;
class vtkPolyData;
class vtkUnsignedCharArray;
class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
class TearOutput
{
public:
  /// Write the timeline's current state. `input` is the torn stage's input (the motion
  /// map's output), `topology` its volumetric cells, `association` / `weights` the arrays
  /// the motion map used (their names are kept).
  /// Under MPI (a timeline of a piece: `controller` and `exchange` given) collective: the
  /// fragments and clusters are those of all pieces, and the points carry global ids.
  void Write(const TearTimeline& timeline,
    const MeshTopology& topology,
    vtkUnstructuredGrid* input,
    vtkIdTypeArray* association,
    vtkDoubleArray* weights,
    vtkUnstructuredGrid* output,
    vtkPolyData* surface,
    vtkMultiProcessController* controller = nullptr,
    mgm::TearExchange* exchange = nullptr);

  /// Forget the cells built (a new input).
  void Clear()
  {
    this->Built = Topology();
    this->Recent.clear();
  }

private:
  void WritePointData(const TearTimeline& timeline,
    vtkUnstructuredGrid* input,
    vtkIdTypeArray* association,
    vtkDoubleArray* weights,
    vtkUnstructuredGrid* output,
    vtkMultiProcessController* controller);
  void WriteCellData(const TearTimeline& timeline,
    const MeshTopology& topology,
    vtkUnstructuredGrid* input,
    vtkUnstructuredGrid* output) const;
  /// The input's field data and the event log (MGM_TearEvents, MGM_TearEventCells).
  void WriteEvents(const TearTimeline& timeline,
    const MeshTopology& topology,
    vtkUnstructuredGrid* input,
    vtkUnstructuredGrid* output) const;
  /// MGM_Displacement: each output point's position less its rest position.
  vtkSmartPointer<vtkDoubleArray> Displacement(const TearTimeline& timeline) const;
  /// Output 1: the fragments' surfaces, crack faces included.
  void WriteSurface(const TearTimeline& timeline,
    vtkUnstructuredGrid* output,
    vtkPolyData* surface) const;
  void BuildCells(const TearTimeline& timeline,
    const MeshTopology& topology,
    vtkUnstructuredGrid* input,
    mgm::TearExchange* exchange);
  /// Built into Recent; a state of Recent back into Built (false: not there).
  void Remember();
  bool Recall(const std::pair<int, std::size_t>& state);
  std::size_t NumberOfOutputPoints(const mgm::TearingMesh& mesh) const
  {
    return this->Built.KeptPoints.empty() && this->Built.OutputPoint.empty()
             ? mesh.NumberOfPoints()
             : this->Built.KeptPoints.size();
  }
  std::size_t MeshPoint(vtkIdType v) const
  {
    return this->Built.KeptPoints.empty() ? static_cast<std::size_t>(v)
                                          : static_cast<std::size_t>(this->Built.KeptPoints[v]);
  }
  /// What a step without a tear shares with the step before (paper 4.3: the topology and
  /// the association change only when a tear does): the cells, the point data but the
  /// displacement, the cell data, the surface's cell data; for (the number of records,
  /// the input).
  struct QuietStep
  {
    std::tuple<std::size_t, vtkUnstructuredGrid*, vtkIdType> Key{ 0, nullptr, 0 };
    vtkSmartPointer<vtkPointData> PointData;
    vtkSmartPointer<vtkCellData> CellData, SurfaceCellData;
  };
  /// The output of one state of the mesh (TearTimeline::MeshState): its cells, fragments
  /// and surface, its clusters, its quiet steps' data.
  struct Topology
  {
    std::pair<int, std::size_t> State{ -1, 0 };
    /// The output's points: a piece's, those its cells use (KeptPoints: the mesh point of
    /// each, OutputPoint: the output point of each mesh point, -1 for none); empty: all.
    std::vector<std::int64_t> KeptPoints;
    std::vector<vtkIdType> OutputPoint;
    vtkSmartPointer<vtkUnsignedCharArray> Types;
    vtkSmartPointer<vtkCellArray> CellArray;
    vtkSmartPointer<vtkIdTypeArray> FaceLocations, Faces;
    vtkSmartPointer<vtkCellArray> Surface;
    std::vector<std::int64_t> Fragments, BoundaryFaces;
    std::int64_t NumberOfFragments = 0;
    vtkSmartPointer<vtkIdTypeArray> Clusters; ///< MGM_Cluster as labelled (null: none)
    bool ClustersKnown = false;
    QuietStep Kept;
  };
  Topology Built; ///< the mesh state written last
  /// The last few states built (a jump back to one of them builds nothing again)
  std::vector<Topology> Recent;
};
} // namespace vtk
} // namespace mgm

#endif
