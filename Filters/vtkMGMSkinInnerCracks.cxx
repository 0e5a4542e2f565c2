// SPDX-License-Identifier: GPL-3.0-or-later
// vtkMGMSkin's inner cracks (ShowInnerCracks): MGM Tear's crack faces (its output 1, on
// port 2) added to the skin, with the skin's arrays, as the mesh moves them.
#include "vtkMGMSkinState.h"

#include "MGMError.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataNormals.h"

#include <algorithm>
#include <string>

using namespace mgm::vtk::skin;

namespace
{
/// An array like `like` (type, name, components) of `n` tuples, all 0.
vtkSmartPointer<vtkDataArray> ZerosLike(vtkDataArray* like, vtkIdType n)
{
  vtkSmartPointer<vtkDataArray> zeros = vtk::TakeSmartPointer(like->NewInstance());
  zeros->SetName(like->GetName());
  zeros->SetNumberOfComponents(like->GetNumberOfComponents());
  zeros->SetNumberOfTuples(n);
  zeros->Fill(0.0);
  return zeros;
}
} // namespace

void vtkMGMSkin::AppendInnerCracks(vtkDataSet* crackFaces, vtkPolyData* output)
{
  // the faces of MGM Tear's fragment surfaces marked MGM_CrackFace, at their points
  vtkDataArray* marked = crackFaces->GetCellData()->GetArray(mgm::vtk::CrackFaceName);
  if (!marked || marked->GetNumberOfTuples() != crackFaces->GetNumberOfCells())
  {
    throw mgm::Error("the crack faces on port 2 have no MGM_CrackFace cell array: connect MGM "
                     "Tear's output 1 (its fragments' surfaces).");
  }
  std::vector<std::int64_t> offsets{ 0 }, corners;
  vtkNew<vtkIdList> face;
  for (vtkIdType f = 0; f < crackFaces->GetNumberOfCells(); ++f)
  {
    if (marked->GetTuple1(f) == 0.0)
    {
      continue;
    }
    crackFaces->GetCellPoints(f, face);
    corners.insert(corners.end(), face->begin(), face->end());
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
  }
  std::vector<std::int64_t> used = corners; // (the points they use, ascending)
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  const auto n = static_cast<vtkIdType>(used.size());
  if (n == 0)
  {
    return;
  }
  for (std::int64_t& c : corners)
  {
    c = std::lower_bound(used.begin(), used.end(), c) - used.begin();
  }
  // with the skin's arrays (0; MGM_SkinMaterial 1, MGM_SkinPointId each point itself,
  // normals the faces')
  vtkNew<vtkPolyData> cracks;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, crackFaces->GetPoint(used[i]));
  }
  cracks->SetPoints(points);
  vtkSmartPointer<vtkCellArray> polys = CellArrayOf(offsets, corners);
  cracks->SetPolys(polys);
  const vtkIdType first = output->GetNumberOfPoints();
  for (int a = 0; a < output->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* like = output->GetPointData()->GetArray(a);
    if (like)
    {
      vtkSmartPointer<vtkDataArray> zeros = ZerosLike(like, n);
      if (like->GetName() && std::string(like->GetName()) == "MGM_SkinPointId")
      {
        for (vtkIdType i = 0; i < n; ++i)
        {
          zeros->SetTuple1(i, static_cast<double>(first + i));
        }
      }
      cracks->GetPointData()->AddArray(zeros);
    }
  }
  const vtkIdType faces = polys->GetNumberOfCells();
  for (int a = 0; a < output->GetCellData()->GetNumberOfArrays(); ++a)
  {
    if (vtkDataArray* like = output->GetCellData()->GetArray(a))
    {
      vtkSmartPointer<vtkDataArray> values = ZerosLike(like, faces);
      if (like->GetName() && std::string(like->GetName()) == "MGM_SkinMaterial")
      {
        values->Fill(1.0);
      }
      cracks->GetCellData()->AddArray(values);
    }
  }
  if (vtkDataArray* normals = output->GetPointData()->GetNormals())
  {
    vtkNew<vtkPolyDataNormals> shade; // (a crack's own normals: its faces')
    shade->SetInputData(cracks);
    shade->SplittingOff();
    shade->ConsistencyOff();
    shade->Update();
    vtkDataArray* faceNormals = shade->GetOutput()->GetPointData()->GetNormals();
    vtkDataArray* own = cracks->GetPointData()->GetArray(normals->GetName());
    if (faceNormals && own && own->GetNumberOfComponents() == 3)
    {
      own->DeepCopy(faceNormals);
      own->SetName(normals->GetName());
    }
    cracks->GetPointData()->SetActiveNormals(normals->GetName());
  }
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(output);
  append->AddInputData(cracks);
  append->Update();
  output->ShallowCopy(append->GetOutput());
}
