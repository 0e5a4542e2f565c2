// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMEnclosingVolume.h"

#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace mgm
{
namespace vtk
{
EnclosingVolume::EnclosingVolume(vtkUnstructuredGrid* mesh)
  : Mesh(mesh)
{
  if (mesh->GetNumberOfCells() > 0)
  {
    this->Locator->SetDataSet(mesh);
    this->Locator->BuildLocator();
  }
  const double* b = mesh->GetBounds();
  this->Tolerance = 1e-9 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                                     (b[5] - b[4]) * (b[5] - b[4]));
}

EnclosingVolume::~EnclosingVolume() = default;

vtkIdType EnclosingVolume::Find(const double x[3], double key[3])
{
  std::fill(key, key + 3, std::numeric_limits<double>::infinity());
  if (this->Mesh->GetNumberOfCells() == 0)
  {
    return -1;
  }
  const double eps = this->Tolerance;
  double box[6] = { x[0] - eps, x[0] + eps, x[1] - eps, x[1] + eps, x[2] - eps, x[2] + eps };
  this->Candidates->Reset();
  this->Locator->FindCellsWithinBounds(box, this->Candidates);
  vtkIdType best = -1;
  std::vector<std::array<double, 3>> points;
  for (vtkIdType i = 0; i < this->Candidates->GetNumberOfIds(); ++i)
  {
    const vtkIdType cell = this->Candidates->GetId(i);
    if (vtkCellTypes::GetDimension(this->Mesh->GetCellType(cell)) != 3)
    {
      continue;
    }
    this->Mesh->GetCell(cell, this->Cell);
    double closest[3], pcoords[3], dist2, weights[VTK_CELL_SIZE];
    int subId;
    const int inside = this->Cell->EvaluatePosition(x, closest, subId, pcoords, dist2, weights);
    if (inside < 0 || (inside == 0 && dist2 > eps * eps))
    {
      continue;
    }
    // the centroid of the distinct points, summed in x, y, z order: numbering-free
    points.clear();
    for (vtkIdType j = 0; j < this->Cell->GetNumberOfPoints(); ++j)
    {
      std::array<double, 3> p;
      this->Cell->GetPoints()->GetPoint(j, p.data());
      points.push_back(p);
    }
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    double c[3] = { 0.0, 0.0, 0.0 };
    for (const auto& p : points)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[k] += p[k];
      }
    }
    for (double& v : c)
    {
      v /= static_cast<double>(points.size());
    }
    if (best < 0 || std::lexicographical_compare(c, c + 3, key, key + 3))
    {
      best = cell;
      std::copy(c, c + 3, key);
    }
  }
  return best;
}
} // namespace vtk
} // namespace mgm
