// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMStage.h"

#include "MGMError.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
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

/// The outputs of a stage that the user stopped carry this mark, so that the stages after
/// it stop too instead of reporting an empty input.
void MarkAborted(vtkInformationVector* outputVector)
{
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* data =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      data->GetInformation()->Set(vtkMGMExecutive::ABORTED(), 1);
    }
  }
}

/// True when the data on this input came from a stage that the user stopped.
bool IsAborted(vtkInformation* inputInformation)
{
  vtkDataObject* data =
    inputInformation ? inputInformation->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
  return data && data->GetInformation()->Has(vtkMGMExecutive::ABORTED());
}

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
  if (this->Collective)
  {
    // over pieces, the processes agree first, and the first reports for all (RequestData)
    if (this->PendingError.empty())
    {
      this->PendingError = message;
    }
    return;
  }
  this->LastError = message;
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
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* data =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      data->GetInformation()->Remove(vtkMGMExecutive::ABORTED()); // (of an earlier abort)
    }
  }
  this->LastError.clear();
  vtkInformation* outInfo = mgm::vtk::RequestedOutput(request, outputVector);
  vtkMultiProcessController* controller = mgm::vtk::PiecesController(outInfo);
  if (!controller)
  {
    return this->ExecuteGuarded(request, inputVector, outputVector);
  }
  // over pieces: every process ends the step as every other does, together (an error,
  // an abort or another step on one of them ends it on all, with one message)
  this->Collective = true;
  this->PendingError.clear();
  int done = 0;
  bool aborted = false;
  try
  {
    try
    {
      // the same particles on every process, empty pieces included (a process that read
      // or moved other ones would trade lists of other sizes)
      mgm::vtk::AgreeOnParticles(
        controller, vtkPointSet::SafeDownCast(vtkDataObject::GetData(inputVector[1], 0)));
      done = this->ExecuteGuarded(request, inputVector, outputVector, &aborted);
    }
    catch (const mgm::vtk::PiecesFailure&)
    {
      throw;
    }
    catch (const mgm::Error& e)
    {
      this->PendingError = e.what(); // (ExecuteGuarded lets nothing else through)
    }
    if (aborted || !done)
    {
      mgm::vtk::FailTogether(controller,
        this->PendingError.empty() ? "failed (no message)." : this->PendingError,
        aborted);
    }
    mgm::vtk::Checkpoint(controller, this->StageName);
  }
  catch (const mgm::vtk::PiecesFailure& failure)
  {
    done = 0;
    aborted = failure.Aborted;
    this->PendingError = failure.what();
  }
  this->Collective = false;
  if (done)
  {
    return 1;
  }
  this->ForgetPartialWork();
  EndWithEmptyOutputs(request, outputVector);
  if (aborted)
  {
    vtkMGMExecutive::AcknowledgeAbort(this, request);
    MarkAborted(outputVector);
    return 1;
  }
  this->LastError = this->PendingError;
  if (controller->GetLocalProcessId() == 0)
  {
    vtkErrorMacro(<< this->StageName << ": " << this->PendingError);
  }
  return 0;
}

int vtkMGMStage::ExecuteGuarded(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector,
  bool* abortedOut)
{
  // an upstream stage stopped by the user: this one stops too, without an error
  if (IsAborted(inputVector[0]->GetInformationObject(0)))
  {
    if (abortedOut)
    {
      *abortedOut = true;
      return 0;
    }
    vtkMGMExecutive::AcknowledgeAbort(this, request);
    EndWithEmptyOutputs(request, outputVector);
    MarkAborted(outputVector);
    return 1;
  }
  // a piece of a distributed mesh may hold no cell (a single-file mesh read on N ranks gives
  // them all to rank 0): that rank's outputs are empty, without an error (a stage whose
  // work is collective runs on its empty piece too)
  vtkInformation* outInfo = mgm::vtk::RequestedOutput(request, outputVector);
  vtkDataSet* mesh = vtkDataSet::GetData(inputVector[0], 0);
  if (mesh && mesh->GetNumberOfCells() == 0 && !this->ExecutesOnEmptyPieces() &&
      mgm::vtk::RequestsPieces(outInfo))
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
    const int done = this->Execute(request, inputVector, outputVector);
    if (!done)
    {
      request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    }
    return done;
  }
  catch (const mgm::vtk::PiecesFailure&)
  {
    throw; // every process knows: RequestData ends the step
  }
  catch (const Aborted&)
  {
    // the user stopped it: empty outputs, nothing half done kept, no error; the flag is
    // cleared and the executive makes the outputs stale, so the next update computes again
    if (abortedOut)
    {
      *abortedOut = true;
      return 0;
    }
    this->ForgetPartialWork();
    vtkMGMExecutive::AcknowledgeAbort(this, request);
    EndWithEmptyOutputs(request, outputVector);
    MarkAborted(outputVector);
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
  this->ForgetPartialWork();
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  return 0;
}

void vtkMGMStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StageName: " << this->StageName << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
