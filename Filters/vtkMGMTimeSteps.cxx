// SPDX-License-Identifier: GPL-3.0-or-later
// The time rules of the stages (vtkMGMPipelineHelpers.h): which time step a stage shows
// and asks for, and the shared-source check of DESIGN.md.
#include "vtkMGMPipelineHelpers.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkSetGet.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

namespace mgm
{
namespace vtk
{
bool FirstTimeStep(vtkInformation* inputInfo, double& time)
{
  auto* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (!inputInfo->Has(key) || inputInfo->Length(key) == 0)
  {
    return false;
  }
  time = inputInfo->Get(key)[0];
  return true;
}

bool SnapToTimeStep(vtkInformation* inputInfo, double t, double& step)
{
  auto* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (!inputInfo->Has(key) || inputInfo->Length(key) == 0)
  {
    return false;
  }
  const double* steps = inputInfo->Get(key);
  const int n = inputInfo->Length(key);
  const double* last = std::upper_bound(steps, steps + n, t);
  step = last == steps ? steps[0] : *(last - 1);
  return true;
}

std::string CheckRequestedTime(vtkInformation* outInfo)
{
  auto* key = vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP();
  if (outInfo && outInfo->Has(key) && std::isnan(outInfo->Get(key)))
  {
    return "the requested time is NaN; ask for a number (UpdateTimeStep(t)).";
  }
  return std::string();
}

bool ReceivedTimeStep(vtkInformation* inputInfo, double& time)
{
  vtkDataObject* data = inputInfo->Get(vtkDataObject::DATA_OBJECT());
  if (!data || !data->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    return false;
  }
  time = data->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
  return true;
}
TimeCheck CheckReceivedTime(vtkInformation* request,
  vtkInformation* inputInfo,
  double wanted,
  int& passes)
{
  double received;
  if (!ReceivedTimeStep(inputInfo, received) || received == wanted)
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    passes = 0;
    return TimeCheck::Ready;
  }
  if (passes < 2)
  {
    ++passes;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return TimeCheck::AskAgain;
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  passes = 0;
  return TimeCheck::Failed;
}

vtkInformation* RequestedOutput(vtkInformation* request, vtkInformationVector* outputVector)
{
  const int port = request && request->Has(vtkExecutive::FROM_OUTPUT_PORT())
                     ? request->Get(vtkExecutive::FROM_OUTPUT_PORT())
                     : 0;
  return outputVector->GetInformationObject(
    port >= 0 && port < outputVector->GetNumberOfInformationObjects() ? port : 0);
}

double RequestedTime(vtkInformation* outInfo, vtkInformation* inputInfo)
{
  double t = 0.0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  else
  {
    FirstTimeStep(inputInfo, t);
  }
  return t;
}

void CopyTimeSteps(vtkInformation* from, vtkInformation* to)
{
  for (auto* key : { vtkStreamingDemandDrivenPipeline::TIME_STEPS(),
         vtkStreamingDemandDrivenPipeline::TIME_RANGE() })
  {
    if (from->Has(key))
    {
      to->CopyEntry(from, key);
    }
    else
    {
      to->Remove(key);
    }
  }
}

void RemoveTimeSteps(vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
}

void RequestRestParticles(vtkInformationVector** inputVector)
{
  inputVector[0]->GetInformationObject(0)->Remove(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double first;
  if (particlesInfo && FirstTimeStep(particlesInfo, first))
  {
    particlesInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), first);
  }
}

} // namespace vtk
} // namespace mgm
