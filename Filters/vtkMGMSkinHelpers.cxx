// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMSkinState.h"

#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace mgm
{
namespace vtk
{
namespace skin
{
/// The cells' points as CSR (64 bits).
void CellsOf(vtkUnstructuredGrid* mesh,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& points)
{
  vtkCellArray* cells = mesh->GetCells();
  const vtkIdType n = cells ? cells->GetNumberOfCells() : 0;
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  points.clear();
  for (vtkIdType c = 0; c < n; ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, count, ids);
    points.insert(points.end(), ids, ids + count);
    offsets[c + 1] = static_cast<std::int64_t>(points.size());
  }
}

/// The cell each cell of `mesh` comes from (MGM_SourceCellId after a tear; else itself).
std::vector<std::int64_t> SourceCells(vtkUnstructuredGrid* mesh)
{
  const vtkIdType n = mesh->GetNumberOfCells();
  std::vector<std::int64_t> source(static_cast<std::size_t>(n));
  auto* ids =
    vtkIdTypeArray::SafeDownCast(mesh->GetCellData()->GetArray(mgm::vtk::SourceCellIdName));
  for (vtkIdType c = 0; c < n; ++c)
  {
    source[c] = ids && ids->GetNumberOfTuples() == n ? ids->GetValue(c) : c;
  }
  return source;
}

/**
 * The weights, in the order of `cell`'s points, of `x` in the tetrahedron of the cell's
 * triangulation whose smallest barycentric coordinate is the largest (the one holding x,
 * or the nearest to holding it; a tetrahedron's own barycentric coordinates, extrapolated
 * outside it: exact for an affine motion, no offset needed); `rest` holds the mesh's
 * points at rest.
 */
void PolyhedronWeights(vtkGenericCell* cell,
  const double x[3],
  const std::vector<double>& rest,
  double* weights)
{
  if (cell->GetCellType() == VTK_TETRA) // (one tetrahedron: the same weights as the star search)
  {
    const vtkIdType* v = cell->GetPointIds()->GetPointer(0);
    if (mgm::BarycentricWeights(
          &rest[3 * v[0]], &rest[3 * v[1]], &rest[3 * v[2]], &rest[3 * v[3]], x, weights))
    {
      return;
    }
  }
  vtkNew<vtkIdList> tetrahedra;
  vtkNew<vtkPoints> unused;
  cell->Triangulate(0, tetrahedra, unused);
  const vtkIdType count = cell->GetNumberOfPoints();
  std::fill(weights, weights + count, 0.0);
  double best = -std::numeric_limits<double>::infinity(), bestWeights[4] = { 0, 0, 0, 0 };
  vtkIdType bestIds[4] = { -1, -1, -1, -1 };
  for (vtkIdType t = 0; t + 3 < tetrahedra->GetNumberOfIds(); t += 4)
  {
    double w[4];
    if (!mgm::BarycentricWeights(&rest[3 * tetrahedra->GetId(t)],
          &rest[3 * tetrahedra->GetId(t + 1)],
          &rest[3 * tetrahedra->GetId(t + 2)],
          &rest[3 * tetrahedra->GetId(t + 3)],
          x,
          w))
    {
      continue;
    }
    const double smallest = *std::min_element(w, w + 4);
    if (smallest > best)
    {
      best = smallest;
      std::copy(w, w + 4, bestWeights);
      for (int k = 0; k < 4; ++k)
      {
        bestIds[k] = tetrahedra->GetId(t + k);
      }
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    for (vtkIdType i = 0; bestIds[k] >= 0 && i < count; ++i)
    {
      if (cell->GetPointId(i) == bestIds[k])
      {
        weights[i] += bestWeights[k];
        break;
      }
    }
  }
}

vtkSmartPointer<vtkCellArray> CellArrayOf(const std::vector<std::int64_t>& offsets,
  const std::vector<std::int64_t>& points)
{
  static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "ids handed over as they are");
  vtkNew<vtkIdTypeArray> cellOffsets, connectivity;
  cellOffsets->SetNumberOfTuples(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), cellOffsets->GetPointer(0));
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(points.size()));
  std::copy(points.begin(), points.end(), connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(cellOffsets, connectivity);
  return cells;
}

vtkSmartPointer<vtkIdTypeArray> PointIdArray(const std::vector<std::int64_t>& of)
{
  static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "ids copied as they are");
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName("MGM_SkinPointId");
  array->SetNumberOfTuples(static_cast<vtkIdType>(of.size()));
  std::copy(of.begin(), of.end(), array->GetPointer(0));
  return array;
}

/// True when every cell of `mesh` is a tetrahedron.
vtkSmartPointer<vtkUnsignedCharArray> KindArray(const std::vector<mgm::SkinKind>& kind, vtkIdType n)
{
  static_assert(sizeof(mgm::SkinKind) == 1, "copied as bytes");
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName("MGM_SkinBinding");
  array->SetNumberOfTuples(n);
  const auto* bytes = reinterpret_cast<const unsigned char*>(kind.data());
  std::copy(bytes, bytes + n, array->GetPointer(0));
  return array;
}

bool TetrahedraOnly(vtkUnstructuredGrid* mesh)
{
  vtkUnsignedCharArray* types = mesh->GetCellTypesArray();
  if (!types)
  {
    return false;
  }
  const unsigned char* type = types->GetPointer(0);
  return std::all_of(
    type, type + types->GetNumberOfTuples(), [](unsigned char t) { return t == VTK_TETRA; });
}

/// A copy of `mesh` whose points are at rest (its points less MGM_Displacement).
vtkSmartPointer<vtkUnstructuredGrid> RestMesh(vtkUnstructuredGrid* mesh, std::vector<double>& rest)
{
  mgm::vtk::CopyPoints(mesh->GetPoints(), rest);
  vtkDataArray* displacement = mesh->GetPointData()->GetArray(mgm::vtk::DisplacementName);
  if (displacement && displacement->GetNumberOfComponents() == 3 &&
      displacement->GetNumberOfTuples() == mesh->GetNumberOfPoints())
  {
    std::vector<double> moved; // (the displacement, copied once)
    mgm::vtk::CopyTuples3(displacement, mesh->GetNumberOfPoints(), moved);
    std::transform(rest.begin(), rest.end(), moved.begin(), rest.begin(), std::minus<double>());
  }
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(mesh->GetNumberOfPoints());
  std::copy(rest.begin(), rest.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  copy->CopyStructure(mesh);
  copy->SetPoints(points);
  return copy;
}
} // namespace skin
} // namespace vtk
} // namespace mgm
