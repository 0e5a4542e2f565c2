// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMMeshTopology.h"

#include "vtkCell.h"
#include "vtkCellTypes.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <map>

namespace mgm
{
namespace vtk
{
namespace
{
/// Faces of a cell type as lists of local point indices.
using FaceTable = std::vector<std::vector<int>>;

FaceTable ReadFaceTable(vtkUnstructuredGrid* mesh, vtkIdType cellId, vtkGenericCell* cell)
{
  mesh->GetCell(cellId, cell);
  vtkIdList* cellPoints = cell->GetPointIds();
  FaceTable table;
  for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
  {
    vtkIdList* facePoints = cell->GetFace(f)->GetPointIds();
    std::vector<int> local;
    for (vtkIdType i = 0; i < facePoints->GetNumberOfIds(); ++i)
    {
      local.push_back(static_cast<int>(cellPoints->IsId(facePoints->GetId(i))));
    }
    table.push_back(local);
  }
  return table;
}
} // namespace

MeshTopology ExtractMeshTopology(vtkUnstructuredGrid* mesh, const std::vector<double>& points)
{
  MeshTopology topology;
  VolumeCells& cells = topology.Cells;
  cells.NumberOfPoints = static_cast<std::size_t>(mesh->GetNumberOfPoints());
  std::map<int, FaceTable> tables;
  vtkNew<vtkGenericCell> cell;
  const vtkIdType numberOfCells = mesh->GetNumberOfCells();
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const int type = mesh->GetCellType(c);
    if (vtkCellTypes::GetDimension(type) != 3)
    {
      continue;
    }
    topology.CellIds.push_back(c);
    vtkIdType npts;
    const vtkIdType* pts;
    if (type == VTK_POLYHEDRON)
    {
      vtkIdType numberOfFaces;
      const vtkIdType* stream;
      mesh->GetFaceStream(c, numberOfFaces, stream);
      for (vtkIdType f = 0; f < numberOfFaces; ++f)
      {
        const vtkIdType n = *stream++;
        cells.FacePoints.insert(cells.FacePoints.end(), stream, stream + n);
        cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
        stream += n;
      }
    }
    else
    {
      auto found = tables.find(type);
      if (found == tables.end())
      {
        found = tables.emplace(type, ReadFaceTable(mesh, c, cell)).first;
      }
      mesh->GetCellPoints(c, npts, pts);
      for (const std::vector<int>& face : found->second)
      {
        for (int local : face)
        {
          cells.FacePoints.push_back(pts[local]);
        }
        cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
      }
    }
    cells.CellFaceOffsets.push_back(static_cast<std::int64_t>(cells.FaceOffsets.size() - 1));
    // centroid of the cell's distinct points
    const std::vector<std::int64_t> ids = cells.CellPoints(cells.NumberOfCells() - 1);
    double centroid[3] = { 0, 0, 0 };
    for (std::int64_t id : ids)
    {
      for (int k = 0; k < 3; ++k)
      {
        centroid[k] += points[3 * id + k];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      topology.Centroids.push_back(centroid[k] / static_cast<double>(ids.size()));
    }
  }
  return topology;
}
} // namespace vtk
} // namespace mgm
