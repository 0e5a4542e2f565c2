// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMMeshTopology.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "MGMError.h"
#include "MGMVolumeCells.h"
#include "vtkMGMPipelineHelpers.h"

#include <algorithm>
#include <string>

namespace mgm
{
namespace vtk
{
namespace
{
/// Faces of a cell type as lists of local point indices.
using FaceTable = std::vector<std::vector<int>>;

FaceTable ReadFaceTable(int type, vtkGenericCell* cell)
{
  // a canonical cell of the type, its points numbered 0..n-1: GetFace then gives the
  // local indices directly (a mesh cell may repeat a point, which would hide them)
  cell->SetCellType(type);
  const vtkIdType n = cell->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    cell->GetPointIds()->SetId(i, i);
    cell->GetPoints()->SetPoint(i, 0.0, 0.0, 0.0);
  }
  FaceTable table;
  for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
  {
    vtkIdList* facePoints = cell->GetFace(f)->GetPointIds();
    std::vector<int> local;
    for (vtkIdType i = 0; i < facePoints->GetNumberOfIds(); ++i)
    {
      local.push_back(static_cast<int>(facePoints->GetId(i)));
    }
    table.push_back(local);
  }
  return table;
}

/// The points a cell of a fixed-size type must have (its canonical cell's).
std::size_t RequiredPoints(const FaceTable& table)
{
  int largest = -1;
  for (const auto& face : table)
  {
    for (int local : face)
    {
      largest = std::max(largest, local);
    }
  }
  return static_cast<std::size_t>(largest + 1);
}

std::string CellName(vtkIdType c, int type)
{
  return "the mesh's cell " + std::to_string(c) + " (" +
         vtkCellTypes::GetClassNameFromTypeId(type) + ")";
}

/// Cells of fixed-size types only: the face table of each type present, then the core
/// fills the cells in parallel. False when the mesh has a polyhedron.
bool ExtractFixedSizeCells(vtkUnstructuredGrid* mesh, MeshTopology& topology)
{
  const vtkIdType numberOfCells = mesh->GetNumberOfCells();
  if (numberOfCells == 0 || !mesh->GetCellTypesArray())
  {
    topology = MeshTopology(); // (a grid after Initialize() has no cell arrays at all)
    topology.Cells.NumberOfPoints = static_cast<std::size_t>(mesh->GetNumberOfPoints());
    return true;
  }
  const unsigned char* types = mesh->GetCellTypesArray()->GetPointer(0);
  std::vector<char> present(256, 0);
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    present[types[c]] = 1;
  }
  if (present[VTK_POLYHEDRON])
  {
    return false;
  }
  std::vector<CellTypeFaces> tables(256);
  vtkNew<vtkGenericCell> cell;
  for (int type = 0; type < 256; ++type)
  {
    if (present[type] && vtkCellTypes::GetDimension(type) == 3)
    {
      FaceTable faces = ReadFaceTable(type, cell);
      tables[type].Points = RequiredPoints(faces);
      tables[type].Faces = std::move(faces);
    }
  }
  vtkCellArray* array = mesh->GetCells();
  VolumeCells& cells = topology.Cells;
  cells.NumberOfPoints = static_cast<std::size_t>(mesh->GetNumberOfPoints());
  auto fill = [&](const auto* offsets, const auto* connectivity)
  {
    return FixedSizeVolumeCells(types,
      offsets,
      connectivity,
      static_cast<std::size_t>(numberOfCells),
      tables,
      cells,
      topology.CellIds);
  };
  static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit ids read as std::int64_t");
  const std::int64_t bad =
    array->IsStorage64Bit()
      ? fill(reinterpret_cast<const std::int64_t*>(array->GetOffsetsArray64()->GetPointer(0)),
          reinterpret_cast<const std::int64_t*>(array->GetConnectivityArray64()->GetPointer(0)))
      : fill(static_cast<const std::int32_t*>(array->GetOffsetsArray32()->GetPointer(0)),
          static_cast<const std::int32_t*>(array->GetConnectivityArray32()->GetPointer(0)));
  if (bad >= 0)
  {
    const int type = types[bad];
    throw Error(CellName(bad, type) + " has " + std::to_string(mesh->GetCells()->GetCellSize(bad)) +
                " points; its type has " + std::to_string(tables[type].Points) + ". Fix the cell.");
  }
  return true;
}
} // namespace

const std::vector<double>& MeshTopology::Centroids(const std::vector<double>& points)
{
  if (!this->CentroidsKnown)
  {
    VolumeCentroids(this->Cells, points.data(), this->CentroidValues);
    this->CentroidsKnown = true;
  }
  return this->CentroidValues;
}

void ExtractMeshTopology(vtkUnstructuredGrid* mesh, MeshTopology& topology)
{
  topology.CentroidsKnown = false;
  if (ExtractFixedSizeCells(mesh, topology))
  {
    return;
  }
  topology = MeshTopology();
  VolumeCells& cells = topology.Cells;
  cells.NumberOfPoints = static_cast<std::size_t>(mesh->GetNumberOfPoints());
  // the face table and point count of each cell type, read once (types are below 256)
  std::vector<FaceTable> tables(256);
  std::vector<std::size_t> required(256, 0);
  vtkNew<vtkGenericCell> cell;
  const vtkIdType numberOfCells = mesh->GetNumberOfCells();
  topology.CellIds.reserve(static_cast<std::size_t>(numberOfCells));
  cells.CellFaceOffsets.reserve(static_cast<std::size_t>(numberOfCells) + 1);
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const int type = mesh->GetCellType(c);
    if (vtkCellTypes::GetDimension(type) != 3)
    {
      continue;
    }
    topology.CellIds.push_back(c);
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    if (type == VTK_POLYHEDRON)
    {
      vtkIdType numberOfFaces;
      const vtkIdType* stream;
      mesh->GetFaceStream(c, numberOfFaces, stream);
      if (!stream || numberOfFaces < 4)
      {
        throw Error(CellName(c, type) + " has " + std::to_string(numberOfFaces) +
                    " faces: a polyhedron needs at least 4; fix its face stream.");
      }
      for (vtkIdType f = 0; f < numberOfFaces; ++f)
      {
        const vtkIdType n = *stream++;
        for (vtkIdType k = 0; k < n; ++k)
        {
          if (stream[k] < 0 || stream[k] >= mesh->GetNumberOfPoints() || n < 3)
          {
            throw Error(CellName(c, type) + " has a face with " + std::to_string(n) +
                        " points, one of them " + std::to_string(stream[k]) + ", of the mesh's " +
                        std::to_string(mesh->GetNumberOfPoints()) + "; fix its face stream.");
          }
        }
        cells.FacePoints.insert(cells.FacePoints.end(), stream, stream + n);
        cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
        stream += n;
      }
    }
    else
    {
      FaceTable& table = tables[type];
      if (table.empty())
      {
        table = ReadFaceTable(type, cell);
        required[type] = RequiredPoints(table);
        const std::size_t faces = table.size() * static_cast<std::size_t>(numberOfCells);
        cells.FaceOffsets.reserve(std::max(cells.FaceOffsets.capacity(), faces + 1));
        cells.FacePoints.reserve(std::max(cells.FacePoints.capacity(), faces * table[0].size()));
      }
      mesh->GetCellPoints(c, npts, pts);
      if (static_cast<std::size_t>(npts) != required[type] || table.empty())
      {
        throw Error(CellName(c, type) + " has " + std::to_string(npts) + " points; its type has " +
                    std::to_string(required[type]) + ". Fix the cell.");
      }
      for (const std::vector<int>& face : table)
      {
        for (int local : face)
        {
          cells.FacePoints.push_back(pts[local]);
        }
        cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
      }
    }
    cells.CellFaceOffsets.push_back(static_cast<std::int64_t>(cells.FaceOffsets.size() - 1));
  }
}

std::string ReadNodeArray(vtkUnstructuredGrid* mesh,
  const char* name,
  int nodeDimension,
  const mgm::vtk::MeshTopology& topology,
  std::vector<double>& values)
{
  vtkDataArray* array =
    nodeDimension == 0 ? mesh->GetPointData()->GetArray(name) : mesh->GetCellData()->GetArray(name);
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return std::string("there is no one-component ") + (nodeDimension == 0 ? "point" : "cell") +
           " array named '" + name + "' on the mesh; name an array of the nodes (" +
           (nodeDimension == 0 ? "point data for vertex nodes" : "cell data for volume nodes") +
           ").";
  }
  const std::string shape = mgm::vtk::CheckArrayShape(array,
    std::string("the node weight array '") + name + "'",
    nodeDimension == 0 ? mesh->GetNumberOfPoints() : mesh->GetNumberOfCells(),
    1);
  if (!shape.empty())
  {
    return shape;
  }
  if (nodeDimension == 0)
  {
    values.resize(array->GetNumberOfTuples());
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      values[i] = array->GetComponent(i, 0);
    }
  }
  else
  {
    values.resize(topology.CellIds.size());
    for (std::size_t v = 0; v < values.size(); ++v)
    {
      values[v] = array->GetComponent(topology.CellIds[v], 0);
    }
  }
  return std::string();
}
} // namespace vtk
} // namespace mgm
