// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMTear.h"

#include "MGMError.h"
#include "MGMMotionFunction.h"
#include "MGMSelection.h"
#include "MGMTear.h"
#include "MGMValidation.h"
#include "vtkMGMMeshTopology.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

vtkStandardNewMacro(vtkMGMTear);

vtkExecutive* vtkMGMTear::CreateDefaultExecutive()
{
  return vtkMGMExecutive::New();
}

namespace
{
constexpr int EventWidth = 11; // the components of MGM_TearEvents

vtkMTimeType PipelineTime(vtkAlgorithm* self, int port)
{
  auto* executive = vtkDemandDrivenPipeline::SafeDownCast(self->GetInputExecutive(port, 0));
  vtkAlgorithm* producer = self->GetInputAlgorithm(port, 0);
  vtkMTimeType t = executive ? executive->GetPipelineMTime() : 0;
  return producer ? std::max(t, producer->GetMTime()) : t;
}
} // namespace

/// The torn mesh carried from one time step to the next.
struct vtkMGMTear::State
{
  // what the state was computed from
  vtkMTimeType MeshPipeline = 0, ParticlePipeline = 0, Parameters = 0;
  std::vector<double> Steps;
  int TargetIndex = 0, RequestedIndex = 0, LastIndex = -1;
  // the rest shape
  mgm::vtk::Particles Rest;
  std::unordered_map<std::int64_t, std::int64_t> RestIndex; // ParticleId -> index
  mgm::vtk::MeshTopology Topology;
  std::unique_ptr<mgm::TearingMesh> Mesh;
  std::vector<mgm::ParticlePair> Pairs;
  std::set<std::pair<std::int64_t, std::int64_t>> Handled;
  std::vector<double> Events;
  std::vector<vtkIdType> EventCells;
  bool WarnedLimit = false, WarnedNoCells = false, WarnedUnknownLink = false;
  // the motion of the points whose particles changed
  mgm::vtk::MotionRecord Motion;
  std::vector<std::int64_t> ChangedPoints;
  mgm::MotionFunction Function;
  bool FunctionBuilt = false;
  std::vector<double> Positions, PreviousParticles;
  std::vector<double> BuildOmega; // the shape matching weights Function was built with
  bool UseBuildOmega = false;     // rebuild Function with them (after a checkpoint)
  // what Advance changes, kept at some steps so that going back in time starts from the
  // nearest earlier one instead of the first step
  struct Checkpoint
  {
    int Index;
    mgm::TearingMesh Mesh;
    std::set<std::pair<std::int64_t, std::int64_t>> Handled;
    std::vector<double> Events;
    std::vector<vtkIdType> EventCells;
    bool WarnedLimit, WarnedNoCells, WarnedUnknownLink, FunctionBuilt;
    std::vector<std::int64_t> ChangedPoints;
    std::vector<double> BuildOmega, Positions, PreviousPositions, PreviousParticles;
  };
  /// copy(kept, now) for every member of a checkpoint but its mesh, and its counterpart in
  /// the state.
  template<typename Copy>
  void EachKept(Checkpoint& c, Copy copy)
  {
    copy(c.Index, this->LastIndex);
    copy(c.Handled, this->Handled);
    copy(c.Events, this->Events);
    copy(c.EventCells, this->EventCells);
    copy(c.WarnedLimit, this->WarnedLimit);
    copy(c.WarnedNoCells, this->WarnedNoCells);
    copy(c.WarnedUnknownLink, this->WarnedUnknownLink);
    copy(c.FunctionBuilt, this->FunctionBuilt);
    copy(c.ChangedPoints, this->ChangedPoints);
    copy(c.BuildOmega, this->BuildOmega);
    copy(c.Positions, this->Positions);
    copy(c.PreviousPositions, this->PreviousPositions);
    copy(c.PreviousParticles, this->PreviousParticles);
  }
  std::vector<Checkpoint> Checkpoints; // ascending Index
  // the output's cells, rebuilt when the topology changes
  int TopologyVersion = 0, CellsVersion = -1;
  vtkSmartPointer<vtkUnsignedCharArray> Types;
  vtkSmartPointer<vtkCellArray> CellArray;
  vtkSmartPointer<vtkIdTypeArray> FaceLocations, Faces;
  vtkSmartPointer<vtkCellArray> Surface;
  std::vector<std::int64_t> Fragments, BoundaryFaces;
  std::int64_t NumberOfFragments = 0;

  std::int64_t IdOf(std::int64_t index) const { return this->Rest.Ids[index]; }

  void Reset(vtkUnstructuredGrid* input,
    vtkIdTypeArray* association,
    vtkDoubleArray* weights,
    vtkDoubleArray* displacement,
    const mgm::vtk::Particles& rest,
    const mgm::vtk::MotionRecord& motion,
    const std::vector<double>& moved);
  void Advance(vtkMGMTear* self,
    vtkPointSet* particles,
    const std::vector<double>& current,
    const std::vector<double>& moved,
    double time);
  void Package(vtkUnstructuredGrid* input,
    vtkIdTypeArray* association,
    vtkDoubleArray* weights,
    vtkUnstructuredGrid* output,
    vtkPolyData* surface);
  /// Keep the state of step LastIndex when it falls on the checkpoints' spacing.
  void KeepCheckpoint();
  /// Go back to the latest checkpoint at or before step `index`; false if there is none.
  bool RestoreCheckpoint(int index);

private:
  std::vector<double> Omega(vtkPointSet* particles) const;
  void MoveChangedPoints(vtkPointSet* particles, const std::vector<double>& current);
  std::vector<mgm::ParticlePair> IntactLinks(vtkPointSet* particles) const;
  void PlaceNewPoints(const mgm::TearResult& result);
  void BuildCells(vtkUnstructuredGrid* input);
  std::vector<double> PreviousPositions;
};

vtkMGMTear::vtkMGMTear()
  : Torn(new State)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkMGMTear::~vtkMGMTear() = default;

int vtkMGMTear::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPointSet");
  return 1;
}

int vtkMGMTear::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkMGMTear::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  for (int port = 0; port < 2; ++port)
  {
    mgm::vtk::CopyTimeSteps(
      inputVector[1]->GetInformationObject(0), outputVector->GetInformationObject(port));
  }
  return 1;
}

int vtkMGMTear::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  State& state = *this->Torn;
  vtkInformation* meshInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const double t = mgm::vtk::RequestedTime(outInfo, particlesInfo);
  // a change anywhere upstream, or here, starts again from the first step
  const vtkMTimeType meshTime = PipelineTime(this, 0), particleTime = PipelineTime(this, 1);
  if (meshTime != state.MeshPipeline || particleTime != state.ParticlePipeline ||
      this->GetMTime() != state.Parameters)
  {
    state.LastIndex = -1;
    state.Checkpoints.clear();
    state.MeshPipeline = meshTime;
    state.ParticlePipeline = particleTime;
    state.Parameters = this->GetMTime();
  }
  double target;
  if (!mgm::vtk::SnapToTimeStep(particlesInfo, t, target))
  {
    state.Steps.clear();
    state.TargetIndex = state.RequestedIndex = 0;
    state.LastIndex = -1;
    meshInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    return 1;
  }
  const double* steps = particlesInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  std::vector<double> all(
    steps, steps + particlesInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  if (all != state.Steps)
  {
    state.Steps = all;
    state.LastIndex = -1;
    state.Checkpoints.clear();
  }
  state.TargetIndex = static_cast<int>(
    std::lower_bound(state.Steps.begin(), state.Steps.end(), target) - state.Steps.begin());
  if (state.LastIndex > state.TargetIndex && !state.RestoreCheckpoint(state.TargetIndex))
  {
    state.LastIndex = -1; // back to the first step
  }
  const int last = state.LastIndex;
  state.RequestedIndex = last >= 0 && last < state.TargetIndex ? last + 1
                         : last == state.TargetIndex           ? last
                                                               : 0;
  const double step = state.Steps[state.RequestedIndex];
  particlesInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), step);
  meshInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), step);
  return 1;
}

namespace
{
/// The particles of a frame in rest order (missing ones stay at rest).
std::vector<double> AlignToRest(const mgm::vtk::Particles& rest, const mgm::vtk::Particles& current)
{
  std::vector<std::int64_t> restIndexOf;
  std::vector<double> aligned(rest.Points);
  if (mgm::vtk::MatchToRest(rest, current, restIndexOf))
  {
    for (std::size_t i = 0; i < current.Size(); ++i)
    {
      if (restIndexOf[i] >= 0)
      {
        std::copy_n(&current.Points[3 * i], 3, &aligned[3 * restIndexOf[i]]);
      }
    }
  }
  return aligned;
}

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

int vtkMGMTear::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  State& state = *this->Torn;
  const bool temporal = !state.Steps.empty();
  const double step = temporal ? state.Steps[state.RequestedIndex] : 0.0;
  if (temporal)
  {
    for (int port = 1; port >= 0; --port)
    {
      vtkInformation* info = inputVector[port]->GetInformationObject(0);
      if (port == 0 && !info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
      {
        continue; // a mesh that is not temporal: its data's time stamp says nothing
      }
      switch (mgm::vtk::CheckReceivedTime(request, info, step, this->Passes[port]))
      {
        case mgm::vtk::TimeCheck::AskAgain:
          return 1;
        case mgm::vtk::TimeCheck::Failed:
          vtkErrorMacro("MGM Tear: the " << (port ? "particles" : "moved mesh")
                                         << " did not arrive at the requested time step " << step
                                         << ".");
          state.LastIndex = -1;
          return 0;
        case mgm::vtk::TimeCheck::Ready:
          break;
      }
    }
  }
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPointSet* particleSet = vtkPointSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  auto fail = [&](const std::string& message)
  {
    vtkErrorMacro("MGM Tear: " << message);
    state.LastIndex = -1;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return 0;
  };

  vtkIdTypeArray* association;
  vtkDoubleArray* associationWeights;
  AssociationArrays(input->GetPointData(), association, associationWeights);
  auto* displacement =
    vtkDoubleArray::SafeDownCast(input->GetPointData()->GetArray(mgm::vtk::DisplacementName));
  mgm::vtk::Particles rest;
  mgm::vtk::MotionRecord motion;
  if (!association || !displacement || !mgm::vtk::ReadRestParticles(input->GetFieldData(), rest) ||
      !mgm::vtk::ReadMotionRecord(input->GetFieldData(), motion))
  {
    return fail(std::string("the input is not the output of MGM Motion Map (it lacks ") +
                mgm::vtk::ParticleIdsName + ", " + mgm::vtk::DisplacementName + " or the " +
                mgm::vtk::MotionParametersName +
                " field data): connect MGM Motion Map to port 0 and the particles to port 1.");
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  std::string problem = mgm::vtk::CheckArrayShape(displacement,
    std::string("the input's ") + mgm::vtk::DisplacementName, numberOfPoints, 3);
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
  if (problem.empty())
  {
    problem = mgm::vtk::CheckRequestedTime(outputVector->GetInformationObject(0));
  }
  mgm::vtk::Particles current;
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractParticles(particleSet, "particles", current);
  }
  std::vector<double> moved;
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractPoints(input, moved);
  }
  if (!problem.empty())
  {
    return fail(problem);
  }
  const std::vector<double> aligned = AlignToRest(rest, current);

  try
  {
    if (state.LastIndex < 0 || state.RequestedIndex == 0)
    {
      state.Reset(input, association, associationWeights, displacement, rest, motion, moved);
    }
    if (state.RequestedIndex > state.LastIndex)
    {
      state.Advance(this, particleSet, aligned, moved, step);
      state.LastIndex = state.RequestedIndex;
      state.KeepCheckpoint();
    }
  }
  catch (const mgm::Error& e)
  {
    return fail(e.what());
  }
  if (temporal && state.LastIndex < state.TargetIndex)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1; // the next step, on the next pass
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  state.Package(input, association, associationWeights, output, surface);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    surface->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  }
  return 1;
}

void vtkMGMTear::State::Reset(vtkUnstructuredGrid* input,
  vtkIdTypeArray* association,
  vtkDoubleArray* weights,
  vtkDoubleArray* displacement,
  const mgm::vtk::Particles& rest,
  const mgm::vtk::MotionRecord& motion,
  const std::vector<double>& moved)
{
  this->Mesh.reset();
  this->LastIndex = -1;
  this->Checkpoints.clear();
  this->UseBuildOmega = false;
  this->Rest = rest;
  this->RestIndex = rest.IndexOfId();
  this->Motion = motion;
  std::vector<double> restPoints(moved);
  const double* d = displacement->GetPointer(0);
  for (std::size_t i = 0; i < restPoints.size(); ++i)
  {
    restPoints[i] -= d[i];
  }
  this->Topology = mgm::vtk::ExtractMeshTopology(input, restPoints);
  if (this->Topology.Cells.NumberOfCells() == 0)
  {
    throw mgm::Error("the mesh has no volumetric cell to tear.");
  }
  const int width = association->GetNumberOfComponents();
  std::vector<std::int64_t> ids;
  const std::string problem = mgm::vtk::AssociationIndices(
    association, weights, input->GetNumberOfPoints(), rest, ids);
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  this->Mesh.reset(new mgm::TearingMesh(this->Topology.Cells,
    restPoints.data(),
    ids.data(),
    weights ? weights->GetPointer(0) : nullptr,
    width,
    rest.Size()));
  this->Pairs = mgm::NeighbourPairs(*this->Mesh, rest.Points.data());
  this->Handled.clear();
  this->Events.clear();
  this->EventCells.clear();
  this->WarnedLimit = this->WarnedNoCells = this->WarnedUnknownLink = false;
  this->ChangedPoints.clear();
  this->FunctionBuilt = false;
  this->Positions = moved;
  this->PreviousPositions = restPoints;
  this->PreviousParticles = rest.Points;
  ++this->TopologyVersion;
}

std::vector<double> vtkMGMTear::State::Omega(vtkPointSet* particles) const
{
  std::vector<double> omega;
  vtkDataArray* array = this->Motion.WeightArray.empty() ||
                            this->Motion.Parameters.Method != mgm::MotionMethod::ShapeMatching
                          ? nullptr
                          : particles->GetPointData()->GetArray(this->Motion.WeightArray.c_str());
  if (array)
  {
    mgm::vtk::Particles current;
    std::string problem = mgm::vtk::ExtractParticles(particles, "particles", current);
    if (problem.empty())
    {
      problem = mgm::vtk::CheckArrayShape(array,
        "the shape matching weight array '" + this->Motion.WeightArray + "'",
        static_cast<vtkIdType>(current.Size()),
        1);
    }
    if (!problem.empty())
    {
      throw mgm::Error(problem);
    }
    std::vector<std::int64_t> restIndexOf;
    omega.assign(this->Rest.Size(), 1.0);
    if (mgm::vtk::MatchToRest(this->Rest, current, restIndexOf))
    {
      for (std::size_t i = 0; i < current.Size(); ++i)
      {
        const double w = array->GetComponent(static_cast<vtkIdType>(i), 0);
        if (!(w > 0.0) || !std::isfinite(w))
        {
          throw mgm::Error("particle " + std::to_string(current.Ids[i]) + " has weight " +
                           mgm::Number(w) + " in '" + this->Motion.WeightArray +
                           "': shape matching's weights must be finite and > 0.");
        }
        if (restIndexOf[i] >= 0)
        {
          omega[restIndexOf[i]] = w;
        }
      }
    }
  }
  return omega;
}

void vtkMGMTear::State::MoveChangedPoints(vtkPointSet* particles,
  const std::vector<double>& current)
{
  const mgm::TearingMesh& mesh = *this->Mesh;
  const std::size_t m = this->ChangedPoints.size(), w = static_cast<std::size_t>(mesh.Width);
  if (m == 0)
  {
    return;
  }
  // the changed points' reference: the rest shape, or the previous frame (eq. 2)
  const bool previous = this->Motion.PreviousReference;
  const std::vector<double>& reference = previous ? this->PreviousPositions : mesh.Rest;
  const std::vector<double>& referenceParticles =
    previous ? this->PreviousParticles : this->Rest.Points;
  std::vector<double> nodes(3 * m), movedNodes(3 * m);
  for (std::size_t k = 0; k < m; ++k)
  {
    std::copy_n(&reference[3 * this->ChangedPoints[k]], 3, &nodes[3 * k]);
  }
  if (previous || !this->FunctionBuilt)
  {
    std::vector<std::int64_t> ids(w * m);
    for (std::size_t k = 0; k < m; ++k)
    {
      std::copy_n(&mesh.Ids[w * this->ChangedPoints[k]], w, &ids[w * k]);
    }
    const std::vector<double> omega =
      this->UseBuildOmega && !previous ? this->BuildOmega : this->Omega(particles);
    this->BuildOmega = omega;
    this->UseBuildOmega = false;
    this->Function.Build(this->Motion.Parameters,
      mgm::Association{ ids.data(), m, mesh.Width },
      nodes.data(),
      referenceParticles.data(),
      this->Rest.Size(),
      omega.empty() ? nullptr : omega.data());
    this->FunctionBuilt = true;
  }
  this->Function.Apply(
    nodes.data(), m, referenceParticles.data(), current.data(), movedNodes.data());
  for (std::size_t k = 0; k < m; ++k)
  {
    std::copy_n(&movedNodes[3 * k], 3, &this->Positions[3 * this->ChangedPoints[k]]);
  }
}

void vtkMGMTear::State::PlaceNewPoints(const mgm::TearResult& result)
{
  const mgm::TearingMesh& mesh = *this->Mesh;
  this->Positions.resize(3 * mesh.NumberOfPoints());
  // points on edges first (copies may copy them), then the copies
  for (const auto& inserted : mesh.Inserted)
  {
    const std::int64_t v = inserted.first;
    if (!std::binary_search(result.ChangedPoints.begin(), result.ChangedPoints.end(), v))
    {
      continue;
    }
    const auto& e = inserted.second;
    for (int k = 0; k < 3; ++k)
    {
      this->Positions[3 * v + k] =
        (1 - e.T) * this->Positions[3 * e.A + k] + e.T * this->Positions[3 * e.B + k];
    }
  }
  for (const auto& copy : result.Copies)
  {
    std::copy_n(&this->Positions[3 * copy.second], 3, &this->Positions[3 * copy.first]);
  }
}

std::vector<mgm::ParticlePair> vtkMGMTear::State::IntactLinks(vtkPointSet* particles) const
{
  std::vector<mgm::ParticlePair> links;
  auto* poly = vtkPolyData::SafeDownCast(particles);
  if (!poly || poly->GetNumberOfLines() == 0)
  {
    return links;
  }
  mgm::vtk::Particles current;
  std::vector<std::int64_t> restIndexOf;
  if (!mgm::vtk::ExtractParticles(particles, "particles", current).empty() ||
      !mgm::vtk::MatchToRest(this->Rest, current, restIndexOf))
  {
    return links;
  }
  vtkNew<vtkIdTypeArray> legacy;
  poly->GetLines()->ExportLegacyFormat(legacy);
  const vtkIdType* c = legacy->GetPointer(0);
  const vtkIdType* end = c + legacy->GetNumberOfValues();
  while (c < end)
  {
    const vtkIdType n = *c++;
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      if (c[k] < 0 || c[k + 1] < 0 || static_cast<std::size_t>(c[k]) >= restIndexOf.size() ||
          static_cast<std::size_t>(c[k + 1]) >= restIndexOf.size())
      {
        continue; // a line to a point that does not exist joins nothing
      }
      const std::int64_t a = restIndexOf[c[k]], b = restIndexOf[c[k + 1]];
      if (a >= 0 && b >= 0 && a != b)
      {
        links.push_back({ std::min(a, b), std::max(a, b), 0.0 });
      }
    }
    c += n;
  }
  return links;
}

void vtkMGMTear::State::Advance(vtkMGMTear* self,
  vtkPointSet* particles,
  const std::vector<double>& current,
  const std::vector<double>& moved,
  double time)
{
  mgm::TearingMesh& mesh = *this->Mesh;
  // 1. where the torn points are at this step
  this->Positions.resize(3 * mesh.NumberOfPoints());
  for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (!mesh.Changed[v])
    {
      std::copy_n(&moved[3 * mesh.SourcePoint[v]], 3, &this->Positions[3 * v]);
    }
  }
  this->MoveChangedPoints(particles, current);

  // 2. the events (paper 4.3)
  std::vector<mgm::TearEvent> events;
  const double elongation = self->GetElongationThreshold();
  const double compression = self->GetCompressionThreshold();
  if (self->GetParticleEvents())
  {
    std::size_t skipped = 0;
    mgm::ParticleEvents(this->Pairs, current.data(), elongation, compression, events, skipped);
  }
  if (self->GetEdgeEvents())
  {
    mgm::EdgeEvents(mesh, this->Positions.data(), elongation, compression, events);
  }
  vtkAbstractArray* linkArray =
    particles->GetFieldData()->GetAbstractArray(mgm::vtk::BrokenLinksName);
  auto* links = vtkDataArray::SafeDownCast(linkArray);
  if (self->GetBrokenLinkEvents() && linkArray &&
      (!links || links->GetNumberOfComponents() != 3))
  {
    throw mgm::Error(std::string("the particles' field array ") + mgm::vtk::BrokenLinksName +
                     " has " + std::to_string(linkArray->GetNumberOfComponents()) +
                     " components of type " + linkArray->GetDataTypeAsString() +
                     "; it needs 3 numbers per link (particle A, particle B, time), or turn "
                     "BrokenLinkEvents off.");
  }
  if (self->GetBrokenLinkEvents() && links)
  {
    for (vtkIdType k = 0; k < links->GetNumberOfTuples(); ++k)
    {
      double link[3];
      links->GetTuple(k, link);
      std::int64_t a, b;
      if (!mgm::IdFromDouble(link[0], a) || !mgm::IdFromDouble(link[1], b) || a == b ||
          std::isnan(link[2]))
      {
        throw mgm::Error(std::string("the broken link ") + std::to_string(k) + " of " +
                         mgm::vtk::BrokenLinksName + " is (" + mgm::Number(link[0]) + ", " +
                         mgm::Number(link[1]) + ", " + mgm::Number(link[2]) +
                         "): a link joins two different particle ids (integers >= 0) and has "
                         "a time; fix the motion's " +
                         mgm::vtk::BrokenLinksName + ".");
      }
      if (link[2] > time)
      {
        continue;
      }
      mgm::TearEvent event;
      event.Kind = mgm::EventKind::BrokenLink;
      event.Ratio = 0.0;
      event.Severity = std::numeric_limits<double>::infinity();
      for (int end = 0; end < 2; ++end)
      {
        const auto id = static_cast<std::int64_t>(link[end]);
        const auto found = this->RestIndex.find(id);
        std::int64_t index = -1;
        if (this->Rest.HasIdArray ? found != this->RestIndex.end()
                                  : id >= 0 && id < static_cast<std::int64_t>(this->Rest.Size()))
        {
          index = this->Rest.HasIdArray ? found->second : id;
        }
        (end == 0 ? event.Pi : event.Pj) = index;
        (end == 0 ? event.A : event.B) = index;
      }
      if (event.Pi < 0 || event.Pj < 0)
      {
        if (!this->WarnedUnknownLink)
        {
          vtkWarningWithObjectMacro(self,
            "MGM Tear: a broken link names particles "
              << link[0] << " and " << link[1]
              << ", which are not both among the rest particles; it is ignored.");
          this->WarnedUnknownLink = true;
        }
        continue;
      }
      events.push_back(event);
    }
  }
  mgm::SortEvents(events);

  // 3. the tears, most severe first, at most MaximumTearsPerStep
  std::vector<mgm::TearEvent> chosen;
  std::size_t waiting = 0;
  for (const mgm::TearEvent& e : events)
  {
    const auto key = std::make_pair(std::min(e.Pi, e.Pj), std::max(e.Pi, e.Pj));
    if (this->Handled.count(key))
    {
      continue;
    }
    if (static_cast<int>(chosen.size()) >= self->GetMaximumTearsPerStep())
    {
      ++waiting;
      continue;
    }
    this->Handled.insert(key);
    chosen.push_back(e);
  }
  const int torn = static_cast<int>(chosen.size());
  bool changed = false;
  // the pieces the particles make: the motion model's intact links when it gives them
  // (lines), else the neighbour pairs not torn
  const std::vector<mgm::ParticlePair> intact = this->IntactLinks(particles);
  const auto plans = intact.empty()
                       ? mgm::PlanTears(this->Pairs, this->Handled, chosen, this->Rest.Size())
                       : mgm::PlanTears(intact, {}, chosen, this->Rest.Size());
  for (const mgm::TearPlan& plan : plans)
  {
    const mgm::TearResult result = mesh.Tear(plan.GroupI, plan.GroupJ, this->Rest.Points.data());
    for (std::size_t n = 0; n < plan.Events.size(); ++n)
    {
      // the plan's first event carries what the tear did
      const mgm::TearEvent& e = chosen[plan.Events[n]];
      const bool particlesNamed =
        e.Kind != mgm::EventKind::EdgeElongation && e.Kind != mgm::EventKind::EdgeCompression;
      const double index = static_cast<double>(this->Events.size() / EventWidth);
      const double first = n == 0 ? 1.0 : 0.0;
      for (double value : { time,
             static_cast<double>(e.Kind),
             static_cast<double>(particlesNamed ? this->IdOf(e.A) : e.A),
             static_cast<double>(particlesNamed ? this->IdOf(e.B) : e.B),
             static_cast<double>(this->IdOf(e.Pi)),
             static_cast<double>(this->IdOf(e.Pj)),
             e.Ratio,
             static_cast<double>(result.Type),
             first * static_cast<double>(result.SplitCells),
             first * static_cast<double>(result.Inserted),
             first * static_cast<double>(result.Duplicated) })
      {
        this->Events.push_back(value);
      }
      for (std::size_t c = 0; n == 0 && c < result.SourceCells.size(); ++c)
      {
        this->EventCells.push_back(static_cast<vtkIdType>(index));
        this->EventCells.push_back(this->Topology.CellIds[result.SourceCells[c]]);
      }
      if (result.Type == mgm::Frontier::NoCells && !this->WarnedNoCells)
      {
        vtkWarningWithObjectMacro(self,
          "MGM Tear at time "
            << time << ": particles " << this->IdOf(e.Pi) << " and " << this->IdOf(e.Pj)
            << " passed a threshold, but one of them drives no point of the mesh: nothing to "
               "tear.");
        this->WarnedNoCells = true;
      }
    }
    if (!result.ChangedPoints.empty())
    {
      changed = true;
      this->PlaceNewPoints(result);
    }
    if (result.SplitCells > 0 || result.Duplicated > 0)
    {
      ++this->TopologyVersion;
    }
  }
  if (waiting > 0 && !this->WarnedLimit)
  {
    vtkWarningWithObjectMacro(self,
      "MGM Tear at time "
        << time << ": " << torn + static_cast<int>(waiting) << " events passed the thresholds; "
        << torn << " tore (MaximumTearsPerStep = " << self->GetMaximumTearsPerStep()
        << "), the others wait for the next time steps. Raise the thresholds if the whole mesh "
           "should not tear at once.");
    this->WarnedLimit = true;
  }

  // 4. from now on the changed points follow their new particles
  if (changed)
  {
    this->ChangedPoints.clear();
    for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      if (mesh.Changed[v])
      {
        this->ChangedPoints.push_back(static_cast<std::int64_t>(v));
      }
    }
    this->FunctionBuilt = false;
    if (!this->Motion.PreviousReference)
    {
      this->MoveChangedPoints(particles, current);
    }
  }
  this->PreviousPositions = this->Positions;
  this->PreviousParticles = current;
}

void vtkMGMTear::State::KeepCheckpoint()
{
  // at most 16 checkpoints, in at most 256 MiB: evenly spaced over the steps (not the
  // first: going back there starts again anyway)
  const mgm::TearingMesh& mesh = *this->Mesh;
  // (faces and their offsets; per point its stars, neighbours, particles and positions)
  const double bytes = 8.0 * (3.0 * static_cast<double>(mesh.Cells.FacePoints.size()) +
                               64.0 * static_cast<double>(mesh.NumberOfPoints()));
  const int most = static_cast<int>(std::min(16.0, 256.0 * 1024 * 1024 / bytes));
  const int count = static_cast<int>(this->Steps.size());
  if (most < 1 || count < 2)
  {
    return;
  }
  const int spacing = (count + most - 1) / most;
  if (this->LastIndex == 0 || this->LastIndex % spacing != 0 ||
      (!this->Checkpoints.empty() && this->Checkpoints.back().Index >= this->LastIndex))
  {
    return;
  }
  this->Checkpoints.push_back(Checkpoint{ 0, mesh });
  this->EachKept(this->Checkpoints.back(), [](auto& kept, const auto& now) { kept = now; });
}

bool vtkMGMTear::State::RestoreCheckpoint(int index)
{
  while (!this->Checkpoints.empty() && this->Checkpoints.back().Index > index)
  {
    this->Checkpoints.pop_back(); // the later ones are made again on the way forward
  }
  if (this->Checkpoints.empty() || !this->Mesh)
  {
    return false;
  }
  *this->Mesh = this->Checkpoints.back().Mesh;
  this->EachKept(this->Checkpoints.back(), [](const auto& kept, auto& now) { now = kept; });
  // the motion function is built again, from the same inputs
  this->UseBuildOmega = this->FunctionBuilt;
  this->FunctionBuilt = false;
  ++this->TopologyVersion;
  return true;
}

void vtkMGMTear::State::BuildCells(vtkUnstructuredGrid* input)
{
  const mgm::TearingMesh& mesh = *this->Mesh;
  const mgm::VolumeCells& cells = mesh.Cells;
  const std::size_t original = this->Topology.Cells.NumberOfCells();
  this->Types = vtkSmartPointer<vtkUnsignedCharArray>::New();
  this->CellArray = vtkSmartPointer<vtkCellArray>::New();
  this->FaceLocations = vtkSmartPointer<vtkIdTypeArray>::New();
  this->Faces = vtkSmartPointer<vtkIdTypeArray>::New();
  bool polyhedra = false;
  std::vector<vtkIdType> points;
  std::vector<std::pair<std::int64_t, std::int64_t>> renamed;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (!mesh.Alive[c])
    {
      continue;
    }
    const std::int64_t firstFace = cells.CellFaceOffsets[c], endFace = cells.CellFaceOffsets[c + 1];
    const int type = c < original ? input->GetCellType(this->Topology.CellIds[c]) : VTK_POLYHEDRON;
    points.clear();
    if (c < original && type != VTK_POLYHEDRON)
    {
      // an input cell: its own point order, with the ids the tears gave it
      vtkIdType n;
      const vtkIdType* ids;
      input->GetCellPoints(this->Topology.CellIds[c], n, ids);
      renamed.clear();
      for (std::int64_t i = cells.FaceOffsets[firstFace]; i < cells.FaceOffsets[endFace]; ++i)
      {
        if (cells.FacePoints[i] != this->Topology.Cells.FacePoints[i])
        {
          renamed.emplace_back(this->Topology.Cells.FacePoints[i], cells.FacePoints[i]);
        }
      }
      for (vtkIdType k = 0; k < n; ++k)
      {
        const auto found = std::find_if(renamed.begin(),
          renamed.end(),
          [&](const std::pair<std::int64_t, std::int64_t>& r) { return r.first == ids[k]; });
        points.push_back(found == renamed.end() ? ids[k] : found->second);
      }
      this->Types->InsertNextValue(static_cast<unsigned char>(type));
      this->CellArray->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
      this->FaceLocations->InsertNextValue(-1);
      continue;
    }
    const std::vector<std::int64_t> distinct = cells.CellPoints(c);
    const bool outward = mgm::CellVolume(cells, c, mesh.Rest.data()) > 0.0;
    if (distinct.size() == 4 && endFace - firstFace == 4)
    {
      // a tetrahedron, ordered so that VTK sees it positive
      points.assign(distinct.begin(), distinct.end());
      const double* x[4];
      for (int k = 0; k < 4; ++k)
      {
        x[k] = &mesh.Rest[3 * points[k]];
      }
      double a[3], b[3], d[3];
      for (int k = 0; k < 3; ++k)
      {
        a[k] = x[1][k] - x[0][k];
        b[k] = x[2][k] - x[0][k];
        d[k] = x[3][k] - x[0][k];
      }
      const double det = a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
                         a[2] * (b[0] * d[1] - b[1] * d[0]);
      if (det < 0.0)
      {
        std::swap(points[1], points[2]);
      }
      this->Types->InsertNextValue(VTK_TETRA);
      this->CellArray->InsertNextCell(4, points.data());
      this->FaceLocations->InsertNextValue(-1);
      continue;
    }
    // a polyhedron, faces turned outwards
    polyhedra = true;
    points.assign(distinct.begin(), distinct.end());
    this->Types->InsertNextValue(VTK_POLYHEDRON);
    this->CellArray->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
    this->FaceLocations->InsertNextValue(this->Faces->GetNumberOfValues());
    this->Faces->InsertNextValue(endFace - firstFace);
    for (std::int64_t f = firstFace; f < endFace; ++f)
    {
      const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
      this->Faces->InsertNextValue(e - b);
      for (std::int64_t i = 0; i < e - b; ++i)
      {
        this->Faces->InsertNextValue(cells.FacePoints[outward || i == 0 ? b + i : e - i]);
      }
    }
  }
  if (!polyhedra)
  {
    this->FaceLocations = nullptr;
    this->Faces = nullptr;
  }
  // fragments and the surface of every fragment, crack faces included
  mgm::FaceConnectivity(mesh, this->Fragments, this->NumberOfFragments, this->BoundaryFaces);
  this->Surface = vtkSmartPointer<vtkCellArray>::New();
  for (std::int64_t f : this->BoundaryFaces)
  {
    const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
    points.assign(cells.FacePoints.begin() + b, cells.FacePoints.begin() + e);
    this->Surface->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
  }
  this->CellsVersion = this->TopologyVersion;
}

void vtkMGMTear::State::Package(vtkUnstructuredGrid* input,
  vtkIdTypeArray* association,
  vtkDoubleArray* associationWeights,
  vtkUnstructuredGrid* output,
  vtkPolyData* surface)
{
  const mgm::TearingMesh& mesh = *this->Mesh;
  if (this->CellsVersion != this->TopologyVersion)
  {
    this->BuildCells(input);
  }
  const auto n = static_cast<vtkIdType>(mesh.NumberOfPoints());
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  std::copy(this->Positions.begin(), this->Positions.end(), xyz->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  output->SetPoints(points);
  if (this->FaceLocations)
  {
    output->SetCells(this->Types, this->CellArray, this->FaceLocations, this->Faces);
  }
  else
  {
    output->SetCells(this->Types, this->CellArray);
  }

  // point data: the input's, from the point each point copies (an edge's point: its end)
  vtkNew<vtkIdList> from, to;
  from->SetNumberOfIds(n);
  to->SetNumberOfIds(n);
  std::vector<vtkIdType> representative(static_cast<std::size_t>(n));
  for (vtkIdType v = 0; v < n; ++v)
  {
    const std::int64_t source = mesh.SourcePoint[v];
    representative[v] = source >= 0 ? source : representative[mesh.Inserted.at(v).A];
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    from->SetId(v, representative[v]);
    to->SetId(v, v);
  }
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(input->GetPointData(), n);
  outPD->CopyData(input->GetPointData(), from, to);
  const int w = mesh.Width;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(association->GetName());
  ids->SetNumberOfComponents(w);
  ids->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n * w; ++i)
  {
    ids->GetPointer(0)[i] = mesh.Ids[i] < 0 ? -1 : this->IdOf(mesh.Ids[i]);
  }
  outPD->AddArray(ids);
  if (associationWeights)
  {
    vtkNew<vtkDoubleArray> weights;
    weights->SetName(associationWeights->GetName());
    weights->SetNumberOfComponents(w);
    weights->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n * w; ++i)
    {
      weights->GetPointer(0)[i] = mesh.Ids[i] < 0 ? -1.0 : mesh.Weights[i];
    }
    outPD->AddArray(weights);
  }
  if (outPD->GetArray(mgm::vtk::ClusterName))
  {
    vtkNew<vtkIdTypeArray> clusters;
    clusters->SetName(mgm::vtk::ClusterName);
    clusters->SetNumberOfTuples(n);
    mgm::LabelClusters(reinterpret_cast<const std::int64_t*>(ids->GetPointer(0)),
      static_cast<std::size_t>(n),
      w,
      reinterpret_cast<std::int64_t*>(clusters->GetPointer(0)));
    outPD->AddArray(clusters);
  }
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName(mgm::vtk::DisplacementName);
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    displacement->GetPointer(0)[i] = this->Positions[i] - mesh.Rest[i];
  }
  outPD->AddArray(displacement);
  vtkNew<vtkIdTypeArray> sourcePoint;
  sourcePoint->SetName(mgm::vtk::SourcePointIdName);
  sourcePoint->SetNumberOfTuples(n);
  std::copy(mesh.SourcePoint.begin(), mesh.SourcePoint.end(), sourcePoint->GetPointer(0));
  outPD->AddArray(sourcePoint);

  // cell data: the input's, from the cell each cell comes from
  const vtkIdType numberOfCells = this->Types->GetNumberOfValues();
  vtkNew<vtkIdList> fromCells, toCells;
  vtkNew<vtkIdTypeArray> sourceCell, fragment;
  sourceCell->SetName(mgm::vtk::SourceCellIdName);
  fragment->SetName(mgm::vtk::FragmentName);
  for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
  {
    if (mesh.Alive[c])
    {
      const vtkIdType inputCell = this->Topology.CellIds[mesh.SourceCell[c]];
      toCells->InsertNextId(fromCells->GetNumberOfIds());
      fromCells->InsertNextId(inputCell);
      sourceCell->InsertNextValue(inputCell);
      fragment->InsertNextValue(this->Fragments[c]);
    }
  }
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(input->GetCellData(), numberOfCells);
  outCD->CopyData(input->GetCellData(), fromCells, toCells);
  outCD->AddArray(sourceCell);
  outCD->AddArray(fragment);

  // field data: the input's and the event log
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkDoubleArray> events;
  events->SetName(mgm::vtk::TearEventsName);
  events->SetNumberOfComponents(EventWidth);
  const char* names[EventWidth] = { "Time",
    "Kind",
    "A",
    "B",
    "ParticleI",
    "ParticleJ",
    "Ratio",
    "Frontier",
    "SplitCells",
    "InsertedPoints",
    "DuplicatedPoints" };
  for (int k = 0; k < EventWidth; ++k)
  {
    events->SetComponentName(k, names[k]);
  }
  events->SetNumberOfTuples(static_cast<vtkIdType>(this->Events.size() / EventWidth));
  std::copy(this->Events.begin(), this->Events.end(), events->GetPointer(0));
  output->GetFieldData()->AddArray(events);
  vtkNew<vtkIdTypeArray> eventCells;
  eventCells->SetName(mgm::vtk::TearEventCellsName);
  eventCells->SetNumberOfComponents(2);
  eventCells->SetComponentName(0, "Event");
  eventCells->SetComponentName(1, "CellId");
  eventCells->SetNumberOfTuples(static_cast<vtkIdType>(this->EventCells.size() / 2));
  std::copy(this->EventCells.begin(), this->EventCells.end(), eventCells->GetPointer(0));
  output->GetFieldData()->AddArray(eventCells);

  // output 1: the fragments' surfaces
  surface->SetPoints(points);
  surface->SetPolys(this->Surface);
  surface->GetPointData()->ShallowCopy(outPD);
  vtkNew<vtkIdTypeArray> faceFragment;
  faceFragment->SetName(mgm::vtk::FragmentName);
  vtkNew<vtkUnsignedCharArray> crack;
  crack->SetName(mgm::vtk::CrackFaceName);
  std::vector<std::int64_t> cellOfFace;
  for (std::int64_t f : this->BoundaryFaces)
  {
    const auto cell =
      std::upper_bound(mesh.Cells.CellFaceOffsets.begin(), mesh.Cells.CellFaceOffsets.end(), f) -
      mesh.Cells.CellFaceOffsets.begin() - 1;
    faceFragment->InsertNextValue(this->Fragments[cell]);
    crack->InsertNextValue(mesh.FaceCrack[f]);
  }
  surface->GetCellData()->AddArray(faceFragment);
  surface->GetCellData()->AddArray(crack);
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
}
