// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMTetrahedralize.h"

#include "MGMError.h"
#include "MGMTetrahedralization.h"
#include "MGMValidation.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkMGMTetrahedralize);

vtkExecutive* vtkMGMTetrahedralize::CreateDefaultExecutive()
{
  return vtkMGMExecutive::New();
}

int vtkMGMTetrahedralize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

std::string vtkMGMTetrahedralize::CheckInput(vtkPolyData* input) const
{
  std::vector<double> inputPoints;
  mgm::vtk::CopyPoints(input->GetPoints(), inputPoints);
  std::string problem = mgm::CheckSurfacePoints(inputPoints);
  if (problem.empty())
  {
    problem = mgm::CheckFinite(
      { { "RadiusEdgeRatio", this->RadiusEdgeRatio }, { "MaximumVolume", this->MaximumVolume } });
  }
  if (!problem.empty())
  {
    return problem;
  }
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->DeepCopy(cells->GetOffsetsArray());
    connectivity->DeepCopy(cells->GetConnectivityArray());
    static_assert(
      sizeof(vtkIdType) == sizeof(std::int64_t), "vtkIdType buffers read as std::int64_t");
    problem = mgm::CheckConnectivity(reinterpret_cast<const std::int64_t*>(offsets->GetPointer(0)),
      static_cast<std::size_t>(cells->GetNumberOfCells()),
      reinterpret_cast<const std::int64_t*>(connectivity->GetPointer(0)),
      static_cast<std::size_t>(connectivity->GetNumberOfValues()),
      static_cast<std::size_t>(input->GetNumberOfPoints()));
    if (!problem.empty())
    {
      return std::string("the surface's") + problem.substr(10);
    }
  }
  return std::string();
}

int vtkMGMTetrahedralize::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || input->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("MGM Tetrahedralize: the input has no polygons; give a closed triangle surface.");
    return 0;
  }
  const std::string problem = this->CheckInput(input);
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Tetrahedralize: " << problem);
    return 0;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(input);
  triangulate->PassLinesOff();
  triangulate->PassVertsOff();
  triangulate->Update();
  vtkPolyData* surface = triangulate->GetOutput();

  std::vector<double> points;
  mgm::vtk::CopyPoints(surface->GetPoints(), points);
  std::vector<std::int64_t> triangles;
  triangles.reserve(3 * surface->GetNumberOfPolys());
  auto iter = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iter->GetCurrentCell(npts, pts);
    triangles.insert(triangles.end(), pts, pts + npts);
  }

  mgm::TetrahedralMesh mesh;
  // progress between the phases (CGAL's repair and TetGen's meshing are single calls); an
  // abort asked for before a phase stops there with an empty output
  auto aborted = [this, request](double fraction)
  {
    this->UpdateProgress(fraction);
    if (!this->GetAbortExecute())
    {
      return false;
    }
    vtkMGMExecutive::AcknowledgeAbort(this, request); // and computed again on the next update
    return true;
  };
  try
  {
    this->NumberOfRepairedIntersections = 0;
    if (aborted(0.05))
    {
      return 1;
    }
    // a triangle soup (an STL, an unmerged export): its coincident points merged first
    this->NumberOfMergedPoints =
      static_cast<vtkIdType>(mgm::MergeCoincidentPoints(points, triangles));
    if (this->RepairSelfIntersections)
    {
      this->NumberOfRepairedIntersections =
        static_cast<vtkIdType>(mgm::RepairSelfIntersections(points, triangles));
    }
    if (aborted(0.3))
    {
      return 1;
    }
    mgm::TetrahedralizationParameters parameters;
    parameters.RadiusEdgeRatio = this->RadiusEdgeRatio;
    parameters.MaximumVolume = this->MaximumVolume > 0.0 ? this->MaximumVolume : -1.0;
    parameters.PreserveSurface = this->PreserveSurface;
    mesh = mgm::Tetrahedralize(points, triangles, parameters);
    if (aborted(0.9))
    {
      return 1;
    }
  }
  catch (const mgm::Error& e)
  {
    vtkErrorMacro("MGM Tetrahedralize: " << e.what());
    return 0;
  }

  const vtkIdType numberOfPoints = static_cast<vtkIdType>(mesh.Points.size() / 3);
  const vtkIdType numberOfTetrahedra = static_cast<vtkIdType>(mesh.Tetrahedra.size() / 4);
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(numberOfPoints);
  std::copy(mesh.Points.begin(), mesh.Points.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> outPoints;
  outPoints->SetData(coordinates);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(numberOfTetrahedra + 1);
  for (vtkIdType t = 0; t <= numberOfTetrahedra; ++t)
  {
    offsets->SetValue(t, 4 * t);
  }
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(4 * numberOfTetrahedra);
  std::copy(mesh.Tetrahedra.begin(), mesh.Tetrahedra.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetPoints(outPoints);
  output->SetCells(VTK_TETRA, cells);
  return 1;
}

void vtkMGMTetrahedralize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "MaximumVolume: " << this->MaximumVolume << "\n";
  os << indent << "PreserveSurface: " << this->PreserveSurface << "\n";
  os << indent << "RepairSelfIntersections: " << this->RepairSelfIntersections << "\n";
  os << indent << "NumberOfMergedPoints: " << this->NumberOfMergedPoints << "\n";
}
