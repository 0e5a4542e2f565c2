// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMFlood.h"

#include "MGMError.h"
#include "MGMGeometricFlood.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkMGMFlood);

vtkMGMFlood::vtkMGMFlood()
{
  this->SetNumberOfInputPorts(2);
}

int vtkMGMFlood::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPointSet");
  return 1;
}

int vtkMGMFlood::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

int vtkMGMFlood::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector*)
{
  inputVector[0]->GetInformationObject(0)->Remove(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double first;
  if (mgm::vtk::FirstTimeStep(particlesInfo, first))
  {
    particlesInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), first);
  }
  return 1;
}

int vtkMGMFlood::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double first = 0.0;
  if (mgm::vtk::FirstTimeStep(particlesInfo, first))
  {
    switch (mgm::vtk::CheckReceivedTime(request, particlesInfo, first, this->Passes))
    {
      case mgm::vtk::TimeCheck::AskAgain:
        return 1;
      case mgm::vtk::TimeCheck::Failed:
        vtkErrorMacro("the particles on port 1 did not arrive at their first time step "
                      << first << "; the particle source ignores time requests.");
        return 0;
      case mgm::vtk::TimeCheck::Ready:
        break;
    }
  }
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPointSet* particleSet = vtkPointSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);

  std::string problem = mgm::vtk::CheckVolumetricMesh(mesh);
  mgm::vtk::Particles particles;
  std::vector<double> nodes;
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractParticles(particleSet, "particles at rest", particles);
  }
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractPoints(mesh, nodes);
  }
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Flood: " << problem);
    return 0;
  }

  const vtkIdType numberOfNodes = mesh->GetNumberOfPoints();
  const int K = this->MaximumNumberOfParticles;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mgm::vtk::FloodIdsName);
  ids->SetNumberOfComponents(K);
  ids->SetNumberOfTuples(numberOfNodes);
  vtkNew<vtkDoubleArray> weights;
  weights->SetName(mgm::vtk::FloodWeightsName);
  weights->SetNumberOfComponents(K);
  weights->SetNumberOfTuples(numberOfNodes);
  static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "vtkIdType must be 64-bit");
  auto* idPointer = reinterpret_cast<std::int64_t*>(ids->GetPointer(0));
  try
  {
    mgm::FloodParameters parameters;
    parameters.MaximumNumberOfParticles = K;
    parameters.Cutoff = this->Cutoff;
    mgm::GeometricFlood(nodes.data(),
      static_cast<std::size_t>(numberOfNodes),
      particles.Points.data(),
      particles.Size(),
      parameters,
      idPointer,
      weights->GetPointer(0));
  }
  catch (const mgm::Error& e)
  {
    vtkErrorMacro("MGM Flood: " << e.what());
    return 0;
  }
  if (particles.HasIdArray) // indices -> ParticleId values
  {
    for (vtkIdType i = 0; i < numberOfNodes * K; ++i)
    {
      idPointer[i] = idPointer[i] < 0 ? -1 : particles.Ids[idPointer[i]];
    }
  }

  output->ShallowCopy(mesh);
  output->GetPointData()->AddArray(ids);
  output->GetPointData()->AddArray(weights);
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(mesh->GetFieldData());
  mgm::vtk::WriteRestParticles(particles, fieldData);
  output->SetFieldData(fieldData);
  output->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
  return 1;
}

void vtkMGMFlood::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Metric: " << this->Metric << " (geometric)\n";
  os << indent << "MaximumNumberOfParticles: " << this->MaximumNumberOfParticles << "\n";
  os << indent << "Cutoff: " << this->Cutoff << "\n";
}
