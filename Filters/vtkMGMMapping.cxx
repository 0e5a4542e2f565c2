// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMMapping.h"

#include "MGMError.h"
#include "MGMValidation.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMFilter.h"
#include "vtkMGMFlood.h"
#include "vtkMGMKernel.h"
#include "vtkMGMMotionMap.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"
#include "vtkMGMPresets.h"
#include "vtkMGMTear.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkMGMMapping);

namespace
{
/// The stages inside report to this filter (GetLastErrorMessage), not to the output window.
void KeepErrorInside(vtkObject*, unsigned long, void*, void*) {}
} // namespace

void vtkMGMMapping::ForwardProgress(vtkObject* caller, unsigned long, void* clientData, void*)
{
  // a stage inside is alive: so is this filter (the flood and the filter share the first
  // 40 %, the motion map and the tear the rest; never backwards); a stop asked of this
  // filter stops the stage
  auto* self = static_cast<vtkMGMMapping*>(clientData);
  auto* stage = static_cast<vtkAlgorithm*>(caller);
  if (self->GetAbortExecute())
  {
    stage->SetAbortExecute(1);
  }
  const bool rest = stage == self->Flood.Get() || stage == self->Selection.Get();
  const double fraction = (rest ? 0.0 : 0.4) + (rest ? 0.4 : 0.6) * stage->GetProgress();
  if (fraction > self->Progress)
  {
    self->Progress = fraction;
    self->UpdateProgress(fraction);
  }
}

vtkMGMMapping::vtkMGMMapping()
  : vtkMGMStage("MGM Mapping", TEMPORAL)
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
  this->SetPreset("Custom");
  this->Selection->SetInputConnection(this->Flood->GetOutputPort());
  this->Motion->SetInputConnection(this->Selection->GetOutputPort());
  this->Tearing->SetInputConnection(this->Motion->GetOutputPort());
  vtkNew<vtkCallbackCommand> errors;
  errors->SetCallback(KeepErrorInside);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(vtkMGMMapping::ForwardProgress);
  progress->SetClientData(this);
  for (vtkMGMStage* stage : this->Stages())
  {
    stage->AddObserver(vtkCommand::ErrorEvent, errors);
    stage->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  vtkNew<vtkCallbackCommand> skinErrors;
  skinErrors->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      // (the message after the object's name: "MGM Skin: ...")
      const std::string text = callData ? static_cast<const char*>(callData) : "";
      const std::size_t at = text.find("MGM Skin: ");
      *static_cast<std::string*>(clientData) =
        at == std::string::npos ? text : text.substr(at + 10);
    });
  skinErrors->SetClientData(&this->SkinError);
  this->Skin->AddObserver(vtkCommand::ErrorEvent, skinErrors);
}

int vtkMGMMapping::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port < 2)
  {
    return this->Superclass::FillInputPortInformation(port, info);
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMGMMapping::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

vtkMGMSkin* vtkMGMMapping::GetSkinStage()
{
  return this->Skin;
}

vtkMGMMapping::~vtkMGMMapping()
{
  this->SetPreset(nullptr);
  this->SetKernel(nullptr);
}

vtkMGMFlood* vtkMGMMapping::GetFloodStage()
{
  return this->Flood;
}
vtkMGMFilter* vtkMGMMapping::GetFilterStage()
{
  return this->Selection;
}
vtkMGMMotionMap* vtkMGMMapping::GetMotionMapStage()
{
  return this->Motion;
}
vtkMGMTear* vtkMGMMapping::GetTearStage()
{
  return this->Tearing;
}

void vtkMGMMapping::SetKernel(vtkMGMKernel* kernel)
{
  vtkSetObjectBodyMacro(Kernel, vtkMGMKernel, kernel);
}

std::array<vtkMGMStage*, 4> vtkMGMMapping::Stages() const
{
  return { this->Flood.Get(), this->Selection.Get(), this->Motion.Get(), this->Tearing.Get() };
}

vtkMTimeType vtkMGMMapping::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  for (vtkMGMStage* stage : this->Stages())
  {
    time = std::max(time, stage->GetMTime());
  }
  return std::max(time, this->Skin->GetMTime());
}

int vtkMGMMapping::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // (the time of the output asked for: the mesh's, or the skin's when only it is shown)
  vtkInformation* asked = mgm::vtk::RequestedOutput(request, outputVector);
  // the stages inside ask their own times; here the particles at the time shown
  inputVector[0]->GetInformationObject(0)->Remove(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  if (vtkInformation* surface = inputVector[2]->GetInformationObject(0))
  {
    surface->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()); // (at rest)
  }
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double step;
  if (mgm::vtk::SnapToTimeStep(particlesInfo, mgm::vtk::RequestedTime(asked, particlesInfo), step))
  {
    particlesInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), step);
  }
  return 1;
}

bool vtkMGMMapping::UpdateStage(vtkMGMStage* stage, double t, const char* what)
{
  if (stage->UpdateTimeStep(t, this->Piece, this->NumberOfPieces, this->GhostLevels))
  {
    vtkDataObject* output = stage->GetOutputDataObject(0);
    if (output && output->GetInformation()->Has(vtkMGMExecutive::ABORTED()))
    {
      this->SetAbortExecute(1); // a stage inside was stopped: so is this filter
      this->ReportProgress(this->Progress);
    }
    return true;
  }
  if (this->GetAbortExecute())
  {
    return false;
  }
  // the stage that failed: this one, or the first before it with an error (a stage that
  // ran without one cleared its own)
  std::string message;
  for (vtkMGMStage* inside : this->Stages())
  {
    if (message.empty() && !inside->GetLastErrorMessage().empty())
    {
      message = std::string("its ") + inside->GetStageName() +
                " stage failed: " + inside->GetLastErrorMessage();
    }
    if (inside == stage)
    {
      break;
    }
  }
  message = message.empty() ? std::string("the ") + what + " inside failed." : message;
  if (this->NumberOfPieces > 1 && mgm::vtk::PiecesController(this->GetOutputInformation(0)))
  {
    // over pieces, the stage inside failed on every process with the same message
    throw mgm::vtk::PiecesFailure(message, false);
  }
  this->ReportError(message);
  return false;
}

vtkPointSet* vtkMGMMapping::RestParticles()
{
  vtkAlgorithmOutput* connection = this->GetInputConnection(1, 0);
  vtkAlgorithm* producer = connection->GetProducer();
  const int port = connection->GetIndex();
  producer->UpdateInformation();
  vtkInformation* info = producer->GetOutputInformation(port);
  double first = 0.0;
  if (mgm::vtk::FirstTimeStep(info, first))
  {
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), first);
  }
  producer->Update(port);
  return vtkPointSet::SafeDownCast(producer->GetOutputDataObject(port));
}

void vtkMGMMapping::ConfigureStages()
{
  // 1. the stages' own defaults, for every parameter a preset or an override sets: on
  // stages of scratch, whose settings go to the stages inside at the end (a setting that
  // does not change leaves its stage as it is, so only what changed runs again)
  vtkNew<vtkMGMFlood> flood;
  vtkNew<vtkMGMFilter> filter;
  vtkNew<vtkMGMMotionMap> motion;
  vtkNew<vtkMGMTear> tear;
  // 2. the preset, its distances in the spacing of the rest particles
  const std::string preset = this->Preset && *this->Preset ? this->Preset : "Custom";
  if (preset != "Custom")
  {
    if (vtkMGMPresets::FindPreset(preset.c_str()) < 0)
    {
      throw mgm::Error("there is no preset named '" + mgm::Excerpt(preset, 200) +
                       "'; the presets are: Custom, " + vtkMGMPresets::GetNames() + ".");
    }
    vtkPointSet* rest = this->RestParticles();
    const std::string problem = vtkMGMPresets::Apply(preset.c_str(),
      vtkMGMPresets::ParticleSpacing(rest),
      rest ? static_cast<int>(rest->GetNumberOfPoints()) : 0,
      flood,
      filter,
      motion,
      tear);
    if (!problem.empty())
    {
      throw mgm::Error(problem);
    }
  }
  // 3. the overrides (unset: -1; NaN or infinite: refused by name, not taken for unset)
  const std::string problem = mgm::CheckFinite({ { "Interval[0]", this->Interval[0] },
    { "Interval[1]", this->Interval[1] },
    { "Beta", this->Beta },
    { "ElongationThreshold", this->ElongationThreshold },
    { "CompressionThreshold", this->CompressionThreshold } });
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  auto over = [](auto value, auto set)
  {
    if (value >= 0)
    {
      set(value);
    }
  };
  over(this->Metric, [&](int v) { flood->SetMetric(v); });
  over(this->MaximumNumberOfParticles, [&](int v) { flood->SetMaximumNumberOfParticles(v); });
  over(this->FilterMode, [&](int v) { filter->SetMode(v); });
  over(this->Count, [&](int v) { filter->SetCount(v); });
  if (this->Interval[0] >= 0 && this->Interval[1] >= 0)
  {
    filter->SetInterval(this->Interval);
  }
  over(this->RelativeInterval, [&](int v) { filter->SetRelativeInterval(v != 0); });
  over(this->Unreached, [&](int v) { filter->SetUnreached(v); });
  over(this->Method, [&](int v) { motion->SetMethod(v); });
  if (this->Kernel)
  {
    motion->SetKernel(this->Kernel);
  }
  over(this->PolynomialTerm, [&](int v) { motion->SetPolynomialTerm(v != 0); });
  over(this->ShapeMatchingMode, [&](int v) { motion->SetShapeMatchingMode(v); });
  over(this->Beta, [&](double v) { motion->SetBeta(v); });
  over(this->Reference, [&](int v) { motion->SetReference(v); });
  over(this->ParticleEvents, [&](int v) { tear->SetParticleEvents(v != 0); });
  over(this->BrokenLinkEvents, [&](int v) { tear->SetBrokenLinkEvents(v != 0); });
  over(this->EdgeEvents, [&](int v) { tear->SetEdgeEvents(v != 0); });
  over(this->ElongationThreshold, [&](double v) { tear->SetElongationThreshold(v); });
  over(this->CompressionThreshold, [&](double v) { tear->SetCompressionThreshold(v); });
  over(this->MaximumTearsPerStep, [&](int v) { tear->SetMaximumTearsPerStep(v); });
  over(this->PartialCracks, [&](int v) { tear->SetPartialCracks(v != 0); });

  // 4. the settings into the stages inside
  this->Flood->SetMetric(flood->GetMetric());
  this->Flood->SetNodeDimension(flood->GetNodeDimension());
  this->Flood->SetArcDimension(flood->GetArcDimension());
  this->Flood->SetMaximumNumberOfParticles(flood->GetMaximumNumberOfParticles());
  this->Flood->SetCutoff(flood->GetCutoff());
  this->Selection->SetMode(filter->GetMode());
  this->Selection->SetCount(filter->GetCount());
  this->Selection->SetInterval(filter->GetInterval());
  this->Selection->SetRelativeInterval(filter->GetRelativeInterval());
  this->Selection->SetUnreached(filter->GetUnreached());
  this->Motion->SetMethod(motion->GetMethod());
  this->Motion->SetPolynomialTerm(motion->GetPolynomialTerm());
  this->Motion->SetShapeMatchingMode(motion->GetShapeMatchingMode());
  this->Motion->SetBeta(motion->GetBeta());
  this->Motion->SetReference(motion->GetReference());
  vtkMGMKernel* kernel = motion->GetKernel();
  vtkMGMKernel* now = this->Motion->GetKernel();
  if (kernel != now &&
      !(kernel && now && std::string(kernel->GetClassName()) == now->GetClassName() &&
        kernel->GetShapeParameter() == now->GetShapeParameter()))
  {
    this->Motion->SetKernel(kernel); // (another kernel, or another shape)
  }
  this->Tearing->SetParticleEvents(tear->GetParticleEvents());
  this->Tearing->SetBrokenLinkEvents(tear->GetBrokenLinkEvents());
  this->Tearing->SetEdgeEvents(tear->GetEdgeEvents());
  this->Tearing->SetElongationThreshold(tear->GetElongationThreshold());
  this->Tearing->SetCompressionThreshold(tear->GetCompressionThreshold());
  this->Tearing->SetMaximumTearsPerStep(tear->GetMaximumTearsPerStep());
  this->Tearing->SetPartialCracks(tear->GetPartialCracks());
  this->Tearing->SetCheckpointMemory(this->CheckpointMemory);
}

int vtkMGMMapping::Execute(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = mgm::vtk::RequestedOutput(request, outputVector);
  const double t = mgm::vtk::RequestedTime(outInfo, inputVector[1]->GetInformationObject(0));
  // the stages inside compute this execution's piece (a split mesh's flood joins them)
  using SDDP = vtkStreamingDemandDrivenPipeline;
  this->Piece =
    outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  this->NumberOfPieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
                           ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
                           : 1;
  this->GhostLevels = outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
                        ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
                        : 0;
  // the stages inside read this filter's own producers: a chain on the same inputs
  vtkAlgorithmOutput* mesh = this->GetInputConnection(0, 0);
  vtkAlgorithmOutput* particles = this->GetInputConnection(1, 0);
  if (this->Flood->GetInputConnection(0, 0) != mesh)
  {
    this->Flood->SetInputConnection(0, mesh);
  }
  for (vtkMGMStage* stage : this->Stages())
  {
    stage->SetNumberOfThreads(this->NumberOfThreads);
    if (stage->GetNumberOfInputConnections(1) == 0 || stage->GetInputConnection(1, 0) != particles)
    {
      stage->SetInputConnection(1, particles);
    }
  }
  // set the stages again when this filter or the particles' pipeline changed (a preset's
  // distances follow the rest spacing); a change of time alone leaves them as they are
  const vtkMTimeType changed =
    std::max(this->vtkObject::GetMTime(), particles->GetProducer()->GetMTime());
  if (changed != this->Configured)
  {
    this->ConfigureStages();
    this->Configured = changed;
  }
  this->Progress = 0.0;
  this->ReportProgress(0.0);
  vtkMGMStage* last = this->Stages()[this->Tear ? 3 : 2];
  if (!this->UpdateStage(this->Selection, t, "filter"))
  {
    return 0;
  }
  this->ReportProgress(std::max(this->Progress, 0.4));
  if (!this->UpdateStage(last, t, this->Tear ? "tear" : "motion map"))
  {
    return 0;
  }
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->ShallowCopy(vtkUnstructuredGrid::SafeDownCast(last->GetOutputDataObject(0)));
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  // the skin, when a surface is connected: carried and torn with the mapped mesh
  vtkPolyData* skin = vtkPolyData::GetData(outputVector, 1);
  skin->Initialize();
  if (this->GetNumberOfInputConnections(2) > 0)
  {
    this->Skin->SetNumberOfThreads(this->NumberOfThreads);
    if (this->Skin->GetInputConnection(0, 0) != last->GetOutputPort())
    {
      this->Skin->SetInputConnection(0, last->GetOutputPort());
    }
    if (this->Skin->GetNumberOfInputConnections(1) == 0 ||
        this->Skin->GetInputConnection(1, 0) != this->GetInputConnection(2, 0))
    {
      this->Skin->SetInputConnection(1, this->GetInputConnection(2, 0));
    }
    if (this->Tear && (this->Skin->GetNumberOfInputConnections(2) == 0 ||
                        this->Skin->GetInputConnection(2, 0) != last->GetOutputPort(1)))
    {
      this->Skin->SetInputConnection(2, last->GetOutputPort(1)); // (the crack faces)
    }
    else if (!this->Tear && this->Skin->GetNumberOfInputConnections(2) > 0)
    {
      this->Skin->RemoveAllInputConnections(2);
    }
    this->SkinError.clear();
    if (!this->Skin->UpdateTimeStep(t, this->Piece, this->NumberOfPieces, this->GhostLevels))
    {
      this->ReportError("its MGM Skin stage failed: " + this->SkinError);
      return 0;
    }
    skin->ShallowCopy(this->Skin->GetOutput());
    skin->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  }
  this->ReportProgress(1.0);
  return 1;
}

void vtkMGMMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << (this->Preset ? this->Preset : "(none)") << "\n";
  os << indent << "Tear: " << this->Tear << "\n";
  os << indent << "CheckpointMemory: " << this->CheckpointMemory << " MiB\n";
  this->Flood->PrintSelf(os, indent.GetNextIndent());
  this->Selection->PrintSelf(os, indent.GetNextIndent());
  this->Motion->PrintSelf(os, indent.GetNextIndent());
  this->Tearing->PrintSelf(os, indent.GetNextIndent());
}
