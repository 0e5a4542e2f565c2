// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMTear.h"

#include "MGMError.h"
#include "MGMTearTimeline.h"
#include "MGMValidation.h"
#include "vtkMGMKernel.h"
#include "vtkMGMMeshTopology.h"
#include "vtkMGMMotionMap.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"
#include "vtkMGMTearInput.h"
#include "vtkMGMTearOutput.h"
#include "vtkMGMTearPieces.h"

#include "vtkCellTypes.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMGMTear);

namespace
{
vtkMTimeType PipelineTime(vtkAlgorithm* self, int port)
{
  auto* executive = vtkDemandDrivenPipeline::SafeDownCast(self->GetInputExecutive(port, 0));
  vtkAlgorithm* producer = self->GetInputAlgorithm(port, 0);
  vtkMTimeType t = executive ? executive->GetPipelineMTime() : 0;
  return producer ? std::max(t, producer->GetMTime()) : t;
}
} // namespace

/// What the torn mesh was computed from, the timeline, and the output built from it.
struct vtkMGMTear::State
{
  vtkMTimeType MeshPipeline = 0, ParticlePipeline = 0, Parameters = 0;
  std::vector<double> Steps;
  int TargetIndex = 0, RequestedIndex = 0;
  mgm::vtk::Particles Rest;
  mgm::vtk::MeshTopology Topology;
  mgm::MotionRecord Motion;
  mgm::TearTimeline Timeline;
  mgm::vtk::TearOutput Output;
  /// Under MPI: the piece made ready to tear, and the trades with the other pieces.
  mgm::vtk::TearPieceSetUp Piece;
  std::unique_ptr<mgm::vtk::ControllerExchange> Exchange;

  void Reset(vtkUnstructuredGrid* input,
    vtkIdTypeArray* association,
    vtkDoubleArray* weights,
    vtkDoubleArray* displacement,
    const mgm::vtk::Particles& rest,
    const mgm::MotionRecord& motion,
    const std::vector<double>& moved,
    vtkMultiProcessController* controller);
};

vtkMGMTear::vtkMGMTear()
  : vtkMGMStage("MGM Tear", TEMPORAL)
  , Torn(new State)
{
  this->SetNumberOfOutputPorts(2);
}

vtkMGMTear::~vtkMGMTear() = default;

int vtkMGMTear::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

namespace
{
/// Empty, or why the tear cannot cut `mesh`: it splits cells by their corners (paper 4.3),
/// and a quadratic or higher-order cell's mid-edge nodes would be left in both pieces.
std::string LinearCellsOnly(vtkUnstructuredGrid* mesh)
{
  vtkUnsignedCharArray* types = mesh->GetCellTypesArray();
  for (vtkIdType c = 0; types && c < types->GetNumberOfTuples(); ++c)
  {
    const unsigned char type = types->GetValue(c);
    if (vtkCellTypes::GetDimension(type) == 3 && !vtkCellTypes::IsLinear(type))
    {
      return "cell " + std::to_string(c) + " is a " + vtkCellTypes::GetClassNameFromTypeId(type) +
             ": the tear cuts linear cells only; give the mesh linear cells (ParaView's "
             "Tessellate, or vtkTessellatorFilter, turns quadratic cells into linear ones).";
    }
  }
  return std::string();
}
} // namespace

int vtkMGMTear::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  State& state = *this->Torn;
  vtkInformation* meshInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  vtkInformation* outInfo = mgm::vtk::RequestedOutput(request, outputVector);
  const double t = mgm::vtk::RequestedTime(outInfo, particlesInfo);
  // a change anywhere upstream, or here, starts again from the first step
  const vtkMTimeType meshTime = PipelineTime(this, 0), particleTime = PipelineTime(this, 1);
  if (meshTime == state.MeshPipeline && particleTime == state.ParticlePipeline &&
      this->GetMTime() != state.Parameters && state.Timeline.ChangeThresholds(this->Parameters()))
  {
    // a threshold changed (or nothing that changes a step): the steps before the first it
    // changes stay, the later ones are walked again
    state.Output.Clear();
    state.Parameters = this->GetMTime();
  }
  if (meshTime != state.MeshPipeline || particleTime != state.ParticlePipeline ||
      this->GetMTime() != state.Parameters)
  {
    state.Timeline.Forget();
    state.MeshPipeline = meshTime;
    state.ParticlePipeline = particleTime;
    state.Parameters = this->GetMTime();
  }
  double target;
  if (!mgm::vtk::SnapToTimeStep(particlesInfo, t, target))
  {
    state.Steps.clear();
    state.TargetIndex = state.RequestedIndex = 0;
    state.Timeline.Forget();
    meshInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    return 1;
  }
  const double* steps = particlesInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  std::vector<double> all(
    steps, steps + particlesInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  if (all != state.Steps)
  {
    state.Steps = all;
    state.Timeline.Forget();
  }
  state.TargetIndex = static_cast<int>(
    std::lower_bound(state.Steps.begin(), state.Steps.end(), target) - state.Steps.begin());
  // back, or forward past a checkpoint: from the latest checkpoint at or before the target
  const int last = state.Timeline.LastIndex(),
            checkpoint = state.Timeline.LatestCheckpoint(state.TargetIndex);
  if ((last > state.TargetIndex || checkpoint > last) &&
      !state.Timeline.RestoreCheckpoint(state.TargetIndex))
  {
    state.Timeline.Rewind(); // back to the first step (the later checkpoints kept)
  }
  const int now = state.Timeline.LastIndex();
  state.RequestedIndex = now >= 0 && now < state.TargetIndex ? now + 1
                         : now == state.TargetIndex          ? now
                                                             : 0;
  const double step = state.Steps[state.RequestedIndex];
  particlesInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), step);
  meshInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), step);
  return 1;
}

namespace
{
/// Which association the motion map used: the filter's, else the flood's.
void AssociationArrays(vtkPointData* pd, vtkIdTypeArray*& ids, vtkDoubleArray*& weights)
{
  ids = vtkIdTypeArray::SafeDownCast(pd->GetArray(mgm::vtk::ParticleIdsName));
  weights = vtkDoubleArray::SafeDownCast(pd->GetArray(mgm::vtk::WeightsName));
  if (!ids)
  {
    ids = vtkIdTypeArray::SafeDownCast(pd->GetArray(mgm::vtk::FloodIdsName));
    weights = vtkDoubleArray::SafeDownCast(pd->GetArray(mgm::vtk::FloodWeightsName));
  }
  if (weights && (!ids || weights->GetNumberOfComponents() != ids->GetNumberOfComponents()))
  {
    weights = nullptr;
  }
}

} // namespace

int vtkMGMTear::Execute(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  State& state = *this->Torn;
  const bool temporal = !state.Steps.empty();
  const double step = temporal ? state.Steps[state.RequestedIndex] : 0.0;
  int result = 0;
  if (temporal && !this->InputsArrived(request, inputVector, step, true, result))
  {
    if (result == 0)
    {
      state.Timeline.Forget();
    }
    return result;
  }
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPointSet* particleSet = vtkPointSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  vtkInformation* outInfo = mgm::vtk::RequestedOutput(request, outputVector);
  vtkMultiProcessController* controller = mgm::vtk::PiecesController(outInfo);
  this->BytesExchanged = 0.0;
  if (!controller && input->GetNumberOfCells() == 0 && mgm::vtk::RequestsPieces(outInfo))
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    output->Initialize(); // an empty piece of a mesh split without processes
    surface->Initialize();
    return 1;
  }
  // a mesh split over processes: each process tears its piece (vtkMGMTearPieces.h)
  const long long received = mgm::vtk::BytesReceived();
  const int done =
    this->TearPiece(request, input, particleSet, output, surface, outInfo, controller);
  this->BytesExchanged = static_cast<double>(mgm::vtk::BytesReceived() - received);
  return done;
}

std::string vtkMGMTear::CheckInput(vtkUnstructuredGrid* input,
  bool empty,
  vtkFieldData* fields,
  vtkIdTypeArray* association,
  vtkDoubleArray* associationWeights,
  vtkDoubleArray* displacement,
  mgm::vtk::Particles& rest,
  mgm::MotionRecord& motion) const
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  std::string problem;
  if ((!empty && (!association || !displacement)) || !mgm::vtk::ReadRestParticles(fields, rest) ||
      !mgm::vtk::ReadMotionRecord(fields, motion))
  {
    problem = std::string("the input is not the output of MGM Motion Map (it lacks ") +
              mgm::vtk::ParticleIdsName + ", " + mgm::vtk::DisplacementName + " or the " +
              mgm::vtk::MotionParametersName +
              " field data): connect MGM Motion Map to port 0 and the particles to port 1.";
  }
  if (problem.empty())
  {
    problem = LinearCellsOnly(input);
  }
  if (problem.empty() && motion.Parameters.Kernel.Type == mgm::KernelType::Custom)
  {
    auto* kernel =
      vtkMGMKernel::SafeDownCast(input->GetInformation()->Get(vtkMGMMotionMap::KERNEL()));
    if (!kernel)
    {
      problem = "the motion map used a custom kernel, which did not come with its output "
                "(a file keeps only the built-in kernels): connect MGM Motion Map to port 0.";
    }
    else
    {
      motion.Parameters.Kernel = mgm::vtk::CoreKernel(kernel);
    }
  }
  if (problem.empty() && !empty)
  {
    problem = mgm::vtk::CheckArrayShape(
      displacement, std::string("the input's ") + mgm::vtk::DisplacementName, numberOfPoints, 3);
  }
  if (problem.empty() && associationWeights)
  {
    problem = mgm::vtk::CheckArrayShape(associationWeights,
      std::string("the input's ") + associationWeights->GetName(),
      numberOfPoints,
      association->GetNumberOfComponents());
  }
  if (problem.empty())
  {
    problem = mgm::CheckFinite({ { "ElongationThreshold", this->ElongationThreshold },
      { "CompressionThreshold", this->CompressionThreshold } });
  }
  if (problem.empty() && this->ElongationThreshold > 0.0 && this->ElongationThreshold < 1.0)
  {
    problem = "ElongationThreshold is " + mgm::Number(this->ElongationThreshold) +
              ": a length over its rest length below 1 tears the mesh at rest; give a ratio "
              "above 1 (1.5 tears where a pair is half as long again), or 0 for no elongation "
              "events.";
  }
  return problem;
}

int vtkMGMTear::TearPiece(vtkInformation* request,
  vtkUnstructuredGrid* input,
  vtkPointSet* particleSet,
  vtkUnstructuredGrid* output,
  vtkPolyData* surface,
  vtkInformation* outInfo,
  vtkMultiProcessController* controller)
{
  State& state = *this->Torn;
  const bool temporal = !state.Steps.empty();
  const double step = temporal ? state.Steps[state.RequestedIndex] : 0.0;
  auto fail = [&](const std::string& message)
  {
    this->ReportError(message);
    state.Timeline.Forget();
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return 0;
  };
  vtkIdTypeArray* association;
  vtkDoubleArray* associationWeights;
  AssociationArrays(input->GetPointData(), association, associationWeights);
  auto* displacement =
    vtkDoubleArray::SafeDownCast(input->GetPointData()->GetArray(mgm::vtk::DisplacementName));
  // an empty piece of a split mesh may have no arrays: the others' field data serve
  const bool empty = controller && input->GetNumberOfPoints() == 0;
  vtkNew<vtkFieldData> fields;
  if (controller)
  {
    mgm::vtk::ShareFieldData(controller, input, fields);
  }
  else
  {
    fields->ShallowCopy(input->GetFieldData());
  }
  mgm::vtk::Particles rest;
  mgm::MotionRecord motion;
  std::string problem = this->CheckInput(
    input, empty, fields, association, associationWeights, displacement, rest, motion);
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (problem.empty())
  {
    problem = mgm::vtk::CheckRequestedTime(outInfo);
  }
  mgm::vtk::TearInput frame;
  if (problem.empty())
  {
    problem = frame.Extract(particleSet, rest, this->BrokenLinkEvents);
  }
  std::vector<double> moved;
  if (problem.empty() && numberOfPoints > 0)
  {
    problem = mgm::vtk::ExtractPoints(input, moved);
  }
  if (controller)
  {
    mgm::vtk::AgreeOnProblem(controller, problem); // every piece goes on, or none
  }
  if (!problem.empty())
  {
    return fail(problem);
  }

  try
  {
    // one step a pass: the progress of the walk to the time asked for
    this->ReportProgress(
      static_cast<double>(state.RequestedIndex) / static_cast<double>(state.TargetIndex + 1));
    if (state.Timeline.LastIndex() < 0 ||
        (state.RequestedIndex == 0 && state.Timeline.LastIndex() != 0))
    {
      state.Reset(
        input, association, associationWeights, displacement, rest, motion, moved, controller);
    }
    if (state.RequestedIndex > state.Timeline.LastIndex())
    {
      mgm::TearFrame now;
      now.Time = step;
      now.Particles = frame.Frame.Aligned.data();
      now.MovedMesh = moved.data();
      now.BrokenLinks = frame.BrokenLinks.data();
      now.NumberOfBrokenLinks = frame.BrokenLinks.size() / 3;
      now.IntactLinks = frame.IntactLinks(particleSet);
      if (!state.Motion.WeightArray.empty() &&
          state.Motion.Parameters.Method == mgm::MotionMethod::ShapeMatching)
      {
        now.Omega = [&]()
        { return frame.Omega(particleSet, state.Motion.WeightArray, state.Rest.Size()); };
      }
      for (const std::string& warning :
        state.Timeline.Advance(state.RequestedIndex, this->Parameters(), now))
      {
        vtkWarningMacro(<< warning);
      }
      state.Timeline.SetCheckpointMemory(1024.0 * 1024.0 * this->CheckpointMemory);
      state.Timeline.KeepCheckpoint(static_cast<int>(state.Steps.size()));
    }
  }
  catch (const mgm::Error& e)
  {
    return fail(e.what());
  }
  if (temporal && state.Timeline.LastIndex() < state.TargetIndex)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1; // the next step, on the next pass
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  state.Output.Write(state.Timeline,
    controller ? state.Piece.Topology : state.Topology,
    input,
    association,
    associationWeights,
    output,
    surface,
    controller,
    state.Exchange.get());
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    surface->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  }
  return 1;
}

void vtkMGMTear::ForgetPartialWork()
{
  this->Torn->Timeline.Forget();
}

mgm::TearParameters vtkMGMTear::Parameters() const
{
  mgm::TearParameters p;
  p.ParticleEvents = this->ParticleEvents;
  p.EdgeEvents = this->EdgeEvents;
  p.BrokenLinkEvents = this->BrokenLinkEvents;
  p.ElongationThreshold = this->ElongationThreshold;
  p.CompressionThreshold = this->CompressionThreshold;
  p.MaximumTearsPerStep = this->MaximumTearsPerStep;
  p.PartialCracks = this->PartialCracks;
  return p;
}

void vtkMGMTear::State::Reset(vtkUnstructuredGrid* input,
  vtkIdTypeArray* association,
  vtkDoubleArray* weights,
  vtkDoubleArray* displacement,
  const mgm::vtk::Particles& rest,
  const mgm::MotionRecord& motion,
  const std::vector<double>& moved,
  vtkMultiProcessController* controller)
{
  this->Rest = rest;
  this->Motion = motion;
  std::vector<double> restPoints(moved);
  const double* d = restPoints.empty() ? nullptr : displacement->GetPointer(0);
  for (std::size_t i = 0; i < restPoints.size(); ++i)
  {
    restPoints[i] -= d[i];
  }
  std::string problem;
  try
  {
    if (input->GetNumberOfCells() > 0)
    {
      mgm::vtk::ExtractMeshTopology(input, this->Topology);
    }
    else
    {
      this->Topology = mgm::vtk::MeshTopology(); // (an empty piece: nothing to extract)
    }
  }
  catch (const mgm::Error& e)
  {
    problem = e.what(); // (under MPI: said on every process, below)
  }
  if (!controller && problem.empty() && this->Topology.Cells.NumberOfCells() == 0)
  {
    throw mgm::Error("the mesh has no volumetric cell to tear.");
  }
  std::vector<std::int64_t> ids;
  if (problem.empty() && input->GetNumberOfPoints() > 0)
  {
    problem =
      mgm::vtk::AssociationIndices(association, weights, input->GetNumberOfPoints(), rest, ids);
  }
  const mgm::TearPieceNumbering* numbering = nullptr;
  int width = association ? association->GetNumberOfComponents() : 0;
  if (controller)
  {
    // a piece: its own volumes and numbering; the association's width of every piece
    mgm::vtk::AgreeOnProblem(controller, problem);
    if (problem.empty())
    {
      problem = mgm::vtk::SetUpTearPiece(controller, input, this->Topology, this->Piece);
    }
    const std::vector<std::int64_t> widths = mgm::vtk::AllGatherIds(controller, { width });
    width = static_cast<int>(*std::max_element(widths.begin(), widths.end()));
    if (!this->Exchange)
    {
      this->Exchange.reset(new mgm::vtk::ControllerExchange(controller));
    }
    numbering = &this->Piece.Numbering;
  }
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  this->Timeline.Reset(controller ? this->Piece.Topology.Cells : this->Topology.Cells,
    restPoints,
    moved,
    ids.data(),
    weights && !ids.empty() ? weights->GetPointer(0) : nullptr,
    width,
    rest.Points,
    rest.Ids,
    mgm::TearMotion{ motion.Parameters, motion.PreviousReference },
    numbering,
    controller ? this->Exchange.get() : nullptr);
  this->Output.Clear();
}

void vtkMGMTear::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParticleEvents: " << this->ParticleEvents << "\n";
  os << indent << "EdgeEvents: " << this->EdgeEvents << "\n";
  os << indent << "BrokenLinkEvents: " << this->BrokenLinkEvents << "\n";
  os << indent << "ElongationThreshold: " << this->ElongationThreshold << "\n";
  os << indent << "CompressionThreshold: " << this->CompressionThreshold << "\n";
  os << indent << "MaximumTearsPerStep: " << this->MaximumTearsPerStep << "\n";
  os << indent << "CheckpointMemory: " << this->CheckpointMemory << " MiB\n";
  os << indent << "PartialCracks: " << this->PartialCracks << "\n";
  os << indent << "BytesExchanged: " << this->BytesExchanged << "\n";
}
