// SPDX-License-Identifier: GPL-3.0-or-later
// Floods a tetrahedron from two particles through the installed MGM::Filters.
#include "vtkMGMFlood.h"

#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cstdio>

int main()
{
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(0, 0, 0);
  corners->InsertNextPoint(1, 0, 0);
  corners->InsertNextPoint(0, 1, 0);
  corners->InsertNextPoint(0, 0, 1);
  vtkNew<vtkUnstructuredGrid> mesh;
  mesh->SetPoints(corners);
  const vtkIdType tetra[4] = { 0, 1, 2, 3 };
  mesh->InsertNextCell(VTK_TETRA, 4, tetra);
  vtkNew<vtkPoints> at;
  at->InsertNextPoint(0.1, 0.1, 0.1);
  at->InsertNextPoint(0.9, 0.05, 0.0);
  vtkNew<vtkPolyData> particles;
  particles->SetPoints(at);
  vtkNew<vtkMGMFlood> flood;
  flood->SetInputData(0, mesh);
  flood->SetInputData(1, particles);
  flood->SetMetricToGeometric();
  flood->SetMaximumNumberOfParticles(1);
  flood->Update();
  vtkDataArray* ids = flood->GetOutput()->GetPointData()->GetArray("MGM_FloodIds");
  if (!ids || ids->GetComponent(0, 0) != 0 || ids->GetComponent(1, 0) != 1)
  {
    std::printf("consumer: wrong flood\n");
    return 1;
  }
  std::printf("consumer: flooded %lld vertices\n", static_cast<long long>(ids->GetNumberOfTuples()));
  return 0;
}
