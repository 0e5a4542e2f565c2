// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMTearPieces.h"

#include "vtkMGMPieces.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <numeric>

namespace mgm
{
namespace vtk
{
std::vector<std::int64_t> ControllerExchange::AllGather(const std::vector<std::int64_t>& mine)
{
  return AllGatherIds(this->Controller, mine);
}

std::vector<double> ControllerExchange::AllGather(const std::vector<double>& mine)
{
  return AllGatherDoubles(this->Controller, mine);
}

std::string SetUpTearPiece(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* input,
  const MeshTopology& all,
  TearPieceSetUp& piece)
{
  // a mesh read whole on one process (empty pieces elsewhere) needs no global ids
  const bool alone = SumOverPieces(controller, input->GetNumberOfPoints() > 0 ? 1 : 0) <= 1;
  PieceVertices vertices;
  std::string problem;
  if (!alone)
  {
    problem = ReadGlobalIds(input, vertices);
    if (!problem.empty() && !input->GetPointData()->GetGlobalIds())
    {
      problem = "this piece of a mesh split over processes has no global point ids (point data "
                "GlobalIds): the tear joins the pieces by them; apply GenerateGlobalIds to the "
                "mesh before the stages.";
    }
  }
  AgreeOnProblem(controller, problem);
  const auto n = static_cast<std::size_t>(input->GetNumberOfPoints());
  mgm::TearPieceNumbering& numbering = piece.Numbering;
  numbering = mgm::TearPieceNumbering();
  if (alone)
  {
    numbering.WholePoint.resize(n);
    std::iota(numbering.WholePoint.begin(), numbering.WholePoint.end(), 0);
  }
  else
  {
    numbering.WholePoint = vertices.GlobalIds;
  }
  // the piece's own volumes (a ghost cell is another piece's), each point named once
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  piece.Topology = MeshTopology();
  mgm::VolumeCells& cells = piece.Topology.Cells;
  cells.NumberOfPoints = n;
  std::vector<std::size_t> own;
  for (std::size_t c = 0; c < all.Cells.NumberOfCells(); ++c)
  {
    if (!ghosts || !(ghosts->GetValue(all.CellIds[c]) & vtkDataSetAttributes::DUPLICATECELL))
    {
      own.push_back(c);
      piece.Topology.CellIds.push_back(all.CellIds[c]);
      for (std::int64_t f = all.Cells.CellFaceOffsets[c]; f < all.Cells.CellFaceOffsets[c + 1]; ++f)
      {
        for (std::int64_t k = all.Cells.FaceOffsets[f]; k < all.Cells.FaceOffsets[f + 1]; ++k)
        {
          const std::int64_t v = all.Cells.FacePoints[k];
          cells.FacePoints.push_back(alone ? v : vertices.Local.at(vertices.GlobalIds[v]));
        }
        cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
      }
      cells.CellFaceOffsets.push_back(static_cast<std::int64_t>(cells.FaceOffsets.size() - 1));
    }
  }
  // the volumes' whole indices: their global cell ids where every piece has them, else
  // in the order of the processes
  std::vector<std::int64_t> cellIds;
  bool haveCellIds = !alone;
  if (haveCellIds)
  {
    problem = ReadVolumeGlobalIds(input, piece.Topology.CellIds, vertices);
    haveCellIds = problem.empty() && (vertices.VolumeGlobalIds.size() == own.size());
  }
  haveCellIds = SumOverPieces(controller, haveCellIds || own.empty() ? 0 : 1) == 0;
  const std::vector<std::int64_t> counts =
    AllGatherIds(controller, { static_cast<std::int64_t>(own.size()) });
  if (haveCellIds && !alone)
  {
    numbering.WholeCell = vertices.VolumeGlobalIds;
  }
  else
  {
    const std::int64_t first = std::accumulate(
      counts.begin(), counts.begin() + controller->GetLocalProcessId(), std::int64_t(0));
    numbering.WholeCell.resize(own.size());
    std::iota(numbering.WholeCell.begin(), numbering.WholeCell.end(), first);
  }
  // the next new indices: after the largest of every piece
  const std::vector<std::int64_t> largest = AllGatherIds(controller,
    { numbering.WholePoint.empty()
        ? -1
        : *std::max_element(numbering.WholePoint.begin(), numbering.WholePoint.end()),
      numbering.WholeCell.empty()
        ? -1
        : *std::max_element(numbering.WholeCell.begin(), numbering.WholeCell.end()) });
  for (std::size_t r = 0; r < largest.size(); r += 2)
  {
    numbering.WholePoints = std::max(numbering.WholePoints, largest[r] + 1);
    numbering.WholeCells = std::max(numbering.WholeCells, largest[r + 1] + 1);
  }
  numbering.OwnSourceCells = numbering.WholeCell;
  std::sort(numbering.OwnSourceCells.begin(), numbering.OwnSourceCells.end());
  return std::string();
}

void ShareFieldData(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* input,
  vtkFieldData* fields)
{
  fields->ShallowCopy(input->GetFieldData());
  const std::vector<std::int64_t> has = AllGatherIds(controller,
    { input->GetNumberOfPoints() > 0 ? 1 : 0, input->GetFieldData()->GetNumberOfArrays() > 0 });
  int first = -1;
  bool missing = false;
  for (std::size_t r = 0; r < has.size(); r += 2)
  {
    first = first < 0 && has[r] ? static_cast<int>(r / 2) : first;
    missing = missing || !has[r + 1];
  }
  if (!missing || first < 0)
  {
    return;
  }
  vtkNew<vtkPolyData> carrier;
  if (controller->GetLocalProcessId() == first)
  {
    carrier->GetFieldData()->ShallowCopy(input->GetFieldData());
  }
  Checkpoint(controller);
  controller->Broadcast(carrier, first);
  if (input->GetFieldData()->GetNumberOfArrays() == 0)
  {
    fields->ShallowCopy(carrier->GetFieldData());
  }
}
} // namespace vtk
} // namespace mgm
