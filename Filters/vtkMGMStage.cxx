// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMStage.h"

#include "MGMError.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <exception>
#include <new>

namespace
{
/// Thrown by ReportProgress when the user asked to abort: not an error.
struct Aborted
{
};

/// This request ends here, every output empty.
void EndWithEmptyOutputs(vtkInformation* request, vtkInformationVector* outputVector)
{
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* data =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      data->Initialize();
    }
  }
}
} // namespace

vtkMGMStage::vtkMGMStage(const char* stageName, TimeRole role, bool particlesOptional)
  : StageName(stageName)
  , Role(role)
  , ParticlesOptional(particlesOptional)
{
  this->SetNumberOfInputPorts(2);
}

vtkMGMStage::~vtkMGMStage() = default;

vtkExecutive* vtkMGMStage::CreateDefaultExecutive()
{
  return vtkMGMExecutive::New();
}

int vtkMGMStage::FillInputPortInformation(int port, vtkInformation* info)
{
  // the particles: any data object here, so that another type (a vtkTable from a CSV
  // reader) gets a message that says what to use instead of the pipeline's type error
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkDataObject");
  if (port == 1 && this->ParticlesOptional)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMGMStage::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  if (this->Role == REST)
  {
    mgm::vtk::RemoveTimeSteps(outputVector);
    return 1;
  }
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    mgm::vtk::CopyTimeSteps(
      inputVector[1]->GetInformationObject(0), outputVector->GetInformationObject(port));
  }
  return 1;
}

int vtkMGMStage::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector*)
{
  mgm::vtk::RequestRestParticles(inputVector);
  return 1;
}

bool vtkMGMStage::InputsArrived(vtkInformation* request,
  vtkInformationVector** inputVector,
  double step,
  bool meshToo,
  int& result)
{
  for (int port = 1; port >= (meshToo ? 0 : 1); --port)
  {
    vtkInformation* info = inputVector[port]->GetInformationObject(0);
    if (port == 0 && !info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
    {
      continue; // a mesh that is not temporal: its data's time stamp says nothing
    }
    switch (mgm::vtk::CheckReceivedTime(request, info, step, this->Passes[port]))
    {
      case mgm::vtk::TimeCheck::AskAgain:
        result = 1; // one more pass: another stage had the particles at its own time
        return false;
      case mgm::vtk::TimeCheck::Failed:
        vtkErrorMacro(<< this->StageName << ": the " << (port ? "particles" : "moved mesh")
                      << " did not arrive at the requested time step " << step << ".");
        result = 0;
        return false;
      case mgm::vtk::TimeCheck::Ready:
        break;
    }
  }
  return true;
}

void vtkMGMStage::ReportProgress(double fraction)
{
  this->UpdateProgress(fraction);
  if (this->GetAbortExecute())
  {
    throw Aborted();
  }
}

void vtkMGMStage::ReportError(const std::string& message)
{
  vtkErrorMacro(<< this->StageName << ": " << message);
}

int vtkMGMStage::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // the shared-source check: a rest stage at the particles' first time step
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double first = 0.0;
  int result = 0;
  if (this->Role == REST && particlesInfo && mgm::vtk::FirstTimeStep(particlesInfo, first) &&
      !this->InputsArrived(request, inputVector, first, false, result))
  {
    return result;
  }
  // a piece of a distributed mesh may hold no cell (a single-file mesh read on N ranks gives
  // them all to rank 0): that rank's outputs are empty, without an error, so that the ranks
  // meet at their next collective step instead of one waiting for the one that failed (a
  // stage whose work is collective runs on its empty piece too)
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataSet* mesh = vtkDataSet::GetData(inputVector[0], 0);
  if (mesh && mesh->GetNumberOfCells() == 0 && !this->ExecutesOnEmptyPieces() &&
      outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) &&
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    EndWithEmptyOutputs(request, outputVector);
    return 1;
  }
  const mgm::vtk::ThreadScope threads(this->NumberOfThreads);
  vtkDataObject* particles = vtkDataObject::GetData(inputVector[1], 0);
  if (particles && !vtkPointSet::SafeDownCast(particles))
  {
    this->ReportError(std::string("the particles on port 1 are a ") + particles->GetClassName() +
                      ", not a point set" +
                      (particles->IsA("vtkTable")
                          ? " (ParaView's CSV reader gives a table): open a motion CSV with the "
                            "MGM Particle Reader (vtkMGMParticleReader), which gives the "
                            "particles at each time step."
                          : ": connect particles (vtkPolyData or another vtkPointSet, e.g. the "
                            "MGM Particle Reader or MGM Mass Interaction)."));
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return 0;
  }
  try
  {
    return this->Execute(request, inputVector, outputVector);
  }
  catch (const Aborted&)
  {
    // the user stopped it: empty outputs, nothing half done kept, no error; the flag is
    // cleared and the executive makes the outputs stale, so the next update computes again
    this->ForgetPartialWork();
    vtkMGMExecutive::AcknowledgeAbort(this, request);
    EndWithEmptyOutputs(request, outputVector);
    return 1;
  }
  catch (const mgm::Error& e)
  {
    this->ReportError(e.what());
  }
  catch (const std::bad_alloc&)
  {
    this->ReportError("out of memory; lower the sizes asked for (or raise MGM_MEMORY_LIMIT_MIB "
                      "only if the machine has the memory).");
  }
  catch (const std::exception& e)
  {
    this->ReportError(std::string("unexpected failure: ") + e.what());
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  return 0;
}

void vtkMGMStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StageName: " << this->StageName << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
