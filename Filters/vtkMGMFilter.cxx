// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMFilter.h"

#include "MGMError.h"
#include "MGMSelection.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <vector>

vtkStandardNewMacro(vtkMGMFilter);

vtkMGMFilter::vtkMGMFilter()
{
  this->SetNumberOfInputPorts(2);
  this->SetInfluenceArrayName("Influence");
}

vtkMGMFilter::~vtkMGMFilter()
{
  this->SetInfluenceArrayName(nullptr);
}

int vtkMGMFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPointSet");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMGMFilter::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

int vtkMGMFilter::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector*)
{
  inputVector[0]->GetInformationObject(0)->Remove(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double first;
  if (particlesInfo && mgm::vtk::FirstTimeStep(particlesInfo, first))
  {
    particlesInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), first);
  }
  return 1;
}

int vtkMGMFilter::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double first = 0.0;
  if (particlesInfo && mgm::vtk::FirstTimeStep(particlesInfo, first))
  {
    switch (mgm::vtk::CheckReceivedTime(request, particlesInfo, first, this->Passes))
    {
      case mgm::vtk::TimeCheck::AskAgain:
        return 1;
      case mgm::vtk::TimeCheck::Failed:
        vtkErrorMacro(
          "the particles on port 1 did not arrive at their first time step " << first << ".");
        return 0;
      case mgm::vtk::TimeCheck::Ready:
        break;
    }
  }
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  auto* floodIds =
    vtkIdTypeArray::SafeDownCast(input->GetPointData()->GetArray(mgm::vtk::FloodIdsName));
  auto* floodWeights =
    vtkDoubleArray::SafeDownCast(input->GetPointData()->GetArray(mgm::vtk::FloodWeightsName));
  mgm::vtk::Particles rest;
  if (!floodIds || !floodWeights || !mgm::vtk::ReadRestParticles(input->GetFieldData(), rest))
  {
    vtkErrorMacro("MGM Filter: the input has no "
                  << mgm::vtk::FloodIdsName << " / " << mgm::vtk::FloodWeightsName
                  << " arrays and rest particles: connect the output of MGM Flood to port 0.");
    return 0;
  }
  const int width = floodIds->GetNumberOfComponents();
  const int count = this->Mode == NEAREST ? 1 : this->Count;
  if (count > width)
  {
    vtkErrorMacro("MGM Filter: Count is "
                  << count << " but the flood kept only " << width
                  << " particles per node; raise the flood's MaximumNumberOfParticles to at least "
                  << count << ".");
    return 0;
  }

  // Coefficients by rest-particle index, from the particles' influence array when given.
  std::vector<double> coefficients(rest.Size(), 1.0);
  vtkPointSet* particleSet = particlesInfo ? vtkPointSet::GetData(particlesInfo) : nullptr;
  vtkDataArray* influence = particleSet && this->InfluenceArrayName
                              ? particleSet->GetPointData()->GetArray(this->InfluenceArrayName)
                              : nullptr;
  const auto restIndex = rest.IndexOfId();
  if (influence)
  {
    mgm::vtk::Particles current;
    std::string problem = mgm::vtk::ExtractParticles(particleSet, "particles at rest", current);
    if (!problem.empty())
    {
      vtkErrorMacro("MGM Filter: " << problem);
      return 0;
    }
    for (std::size_t i = 0; i < current.Size(); ++i)
    {
      std::int64_t index = static_cast<std::int64_t>(i);
      if (rest.HasIdArray)
      {
        auto found = restIndex.find(current.Ids[i]);
        index = found == restIndex.end() ? -1 : found->second;
      }
      if (index >= 0 && static_cast<std::size_t>(index) < coefficients.size())
      {
        coefficients[index] = influence->GetComponent(static_cast<vtkIdType>(i), 0);
      }
    }
  }

  // ParticleId values -> rest indices for the core, and back.
  const vtkIdType numberOfNodes = input->GetNumberOfPoints();
  std::vector<std::int64_t> candidates(reinterpret_cast<std::int64_t*>(floodIds->GetPointer(0)),
    reinterpret_cast<std::int64_t*>(floodIds->GetPointer(0)) + numberOfNodes * width);
  if (rest.HasIdArray)
  {
    for (std::int64_t& id : candidates)
    {
      id = id < 0 ? -1 : restIndex.at(id);
    }
  }
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mgm::vtk::ParticleIdsName);
  ids->SetNumberOfComponents(count);
  ids->SetNumberOfTuples(numberOfNodes);
  vtkNew<vtkDoubleArray> weights;
  weights->SetName(mgm::vtk::WeightsName);
  weights->SetNumberOfComponents(count);
  weights->SetNumberOfTuples(numberOfNodes);
  vtkNew<vtkIdTypeArray> clusters;
  clusters->SetName(mgm::vtk::ClusterName);
  clusters->SetNumberOfTuples(numberOfNodes);
  auto* idPointer = reinterpret_cast<std::int64_t*>(ids->GetPointer(0));
  try
  {
    mgm::SelectBest(candidates.data(),
      floodWeights->GetPointer(0),
      static_cast<std::size_t>(numberOfNodes),
      width,
      coefficients.data(),
      coefficients.size(),
      count,
      idPointer,
      weights->GetPointer(0));
  }
  catch (const mgm::Error& e)
  {
    vtkErrorMacro("MGM Filter: " << e.what());
    return 0;
  }
  mgm::LabelClusters(idPointer,
    static_cast<std::size_t>(numberOfNodes),
    count,
    reinterpret_cast<std::int64_t*>(clusters->GetPointer(0)));
  if (rest.HasIdArray)
  {
    for (vtkIdType i = 0; i < numberOfNodes * count; ++i)
    {
      idPointer[i] = idPointer[i] < 0 ? -1 : rest.Ids[idPointer[i]];
    }
  }

  output->ShallowCopy(input);
  output->GetPointData()->AddArray(ids);
  output->GetPointData()->AddArray(weights);
  output->GetPointData()->AddArray(clusters);
  return 1;
}

void vtkMGMFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == NEAREST ? "Nearest" : "Count") << "\n";
  os << indent << "Count: " << this->Count << "\n";
  os << indent
     << "InfluenceArrayName: " << (this->InfluenceArrayName ? this->InfluenceArrayName : "(none)")
     << "\n";
}
