// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMMotionMap.h"

#include "MGMError.h"
#include "MGMMotionMap.h"
#include "MGMValidation.h"
#include "vtkMGMGaussianKernel.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMGMMotionMap);

vtkCxxSetObjectMacro(vtkMGMMotionMap, Kernel, vtkMGMKernel);
vtkInformationKeyMacro(vtkMGMMotionMap, KERNEL, ObjectBase);

/// What depends on the rest shape only, kept while only time changes.
struct vtkMGMMotionMap::Cache
{
  // Reference INITIAL: the mapping of the rest shape.
  vtkMTimeType InputTime = 0;
  vtkMTimeType ParameterTime = 0;
  vtkDataObject* Input = nullptr;
  mgm::MotionFunction Rest;
  // Reference PREVIOUS: the last frame computed, from which the next one continues.
  int PreviousIndex = -1;
  vtkDataObject* PreviousInput = nullptr;
  vtkMTimeType PreviousInputTime = 0;
  vtkMTimeType PreviousParameterTime = 0;
  std::vector<double> PreviousNodes, PreviousParticles;
  // The output's arrays of the last frame, written again in place when nothing else holds
  // them (no page faults of fresh memory each frame); else new ones.
  vtkSmartPointer<vtkPoints> Moved;
  vtkSmartPointer<vtkDoubleArray> Displacement;
  // The time steps of the particles and the one asked for downstream.
  std::vector<double> Steps;
  int TargetIndex = 0;
  int RequestedIndex = 0;
};

namespace
{
int IndexOf(const std::vector<double>& steps, double t)
{
  const auto found = std::lower_bound(steps.begin(), steps.end(), t);
  return found == steps.end() ? static_cast<int>(steps.size()) - 1
                              : static_cast<int>(found - steps.begin());
}
} // namespace

/// What the motion map reads from its inputs: the rest shape's part (the association as
/// rest indices, the rest nodes and particles) is read and checked once and kept while the
/// input is unchanged (its MTime); a frame reads only the particles.
struct vtkMGMMotionMap::Inputs
{
  vtkDataObject* Source = nullptr; ///< the input the rest part was read from
  vtkMTimeType SourceTime = 0;
  mgm::vtk::Particles Rest;
  std::vector<std::int64_t> Ids; ///< rest particle indices, Width per node
  int Width = 0;
  std::vector<double> RestNodes;
  std::vector<std::int64_t> Driving; ///< the rest particles that drive a node
  // the frame
  mgm::vtk::ParticleFrame Frame;
  std::vector<double> Omega; ///< empty: 1 for every particle
};

namespace
{
/**
 * A decreasing kernel phi(e r) (paper eq. 4-5, 7) measures distances in 1 / e: refused when
 * e times the rest particles' extent D is so small that every particle weighs the same (a 0
 * or a negative shape, clamped to 1e-12, comes here) or so large that the weights underflow.
 * (The thin-plate spline with the affine term does not depend on e.)
 */
void CheckKernelScale(double shape, const std::vector<double>& rest)
{
  double lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < rest.size(); ++i)
  {
    lo[i % 3] = i < 3 ? rest[i] : std::min(lo[i % 3], rest[i]);
    hi[i % 3] = i < 3 ? rest[i] : std::max(hi[i % 3], rest[i]);
  }
  const double extent = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const double scaled = shape * extent;
  if (extent > 0.0 && (scaled < 1e-6 || scaled > 1e6))
  {
    throw mgm::Error("the kernel's ShapeParameter " + mgm::Number(shape) + " times the rest " +
                     "particles' extent " + mgm::Number(extent) + " is " + mgm::Number(scaled) +
                     (scaled < 1e-6 ? ": every particle would weigh the same"
                                    : ": every weight would underflow to 0") +
                     "; give a ShapeParameter near 1 / (the particles' spacing), e.g. " +
                     mgm::Number(std::pow(10.0, std::round(std::log10(10.0 / extent)))) + ".");
  }
}
} // namespace

vtkMGMMotionMap::vtkMGMMotionMap()
  : vtkMGMStage("MGM Motion Map", TEMPORAL)
  , Mapping(new Cache)
  , Known(new Inputs)
{
  this->Kernel = vtkMGMGaussianKernel::New();
}

vtkMGMMotionMap::~vtkMGMMotionMap()
{
  this->SetKernel(nullptr);
  this->SetShapeMatchingWeightArrayName(nullptr);
}

vtkMTimeType vtkMGMMotionMap::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  return this->Kernel ? std::max(own, this->Kernel->GetMTime()) : own;
}

int vtkMGMMotionMap::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  inputVector[0]->GetInformationObject(0)->Remove(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const double t = mgm::vtk::RequestedTime(outInfo, particlesInfo);
  Cache& cache = *this->Mapping;
  double target;
  if (!mgm::vtk::SnapToTimeStep(particlesInfo, t, target))
  {
    cache.Steps.clear();
    return 1;
  }
  const double* steps = particlesInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  cache.Steps.assign(
    steps, steps + particlesInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  cache.TargetIndex = IndexOf(cache.Steps, target);
  cache.RequestedIndex = cache.TargetIndex;
  if (this->Reference == PREVIOUS && cache.TargetIndex > 0)
  {
    // forward from the last frame computed; back in time (or nothing yet): from the start
    const int last = cache.PreviousIndex;
    cache.RequestedIndex = last >= 0 && last < cache.TargetIndex ? last + 1
                           : last == cache.TargetIndex           ? last
                                                                 : 1;
  }
  this->RequestedStep = cache.Steps[cache.RequestedIndex];
  particlesInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->RequestedStep);
  return 1;
}

namespace
{
std::string AtStep(double step)
{
  return "at time step " + mgm::Number(step) + ", ";
}
} // namespace

void vtkMGMMotionMap::ReadRest(vtkUnstructuredGrid* input, Inputs& in) const
{
  if (in.Source == input && in.SourceTime == input->GetMTime())
  {
    return;
  }
  in.Source = nullptr;
  vtkPointData* pd = input->GetPointData();
  auto* association = vtkIdTypeArray::SafeDownCast(pd->GetArray(mgm::vtk::ParticleIdsName));
  if (!association)
  {
    association = vtkIdTypeArray::SafeDownCast(pd->GetArray(mgm::vtk::FloodIdsName));
  }
  if (!association && input->GetCellData()->GetArray(mgm::vtk::FloodIdsName))
  {
    throw mgm::Error("the mapping is on volumes (the flood's NodeDimension is 3); the motion "
                     "map moves vertices: flood with NodeDimension 0 (vertices).");
  }
  if (!association || !mgm::vtk::ReadRestParticles(input->GetFieldData(), in.Rest))
  {
    throw mgm::Error(std::string("the input has no ") + mgm::vtk::ParticleIdsName + " (or " +
                     mgm::vtk::FloodIdsName +
                     ") array and rest particles: connect the output of MGM Filter (or MGM "
                     "Flood) to port 0.");
  }
  in.Width = association->GetNumberOfComponents();
  std::string problem =
    mgm::vtk::AssociationIndices(association, nullptr, input->GetNumberOfPoints(), in.Rest, in.Ids);
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractPoints(input, in.RestNodes);
  }
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  std::vector<char> drives(in.Rest.Size(), 0);
  for (const std::int64_t id : in.Ids)
  {
    if (id >= 0)
    {
      drives[id] = 1;
    }
  }
  in.Driving.clear();
  for (std::size_t p = 0; p < drives.size(); ++p)
  {
    if (drives[p])
    {
      in.Driving.push_back(static_cast<std::int64_t>(p));
    }
  }
  in.Source = input;
  in.SourceTime = input->GetMTime();
}

void vtkMGMMotionMap::ReadFrame(vtkPointSet* particleSet, double step, Inputs& in) const
{
  const mgm::vtk::Particles& rest = in.Rest;
  std::string problem = mgm::vtk::ExtractFrame(particleSet, rest, in.Frame);
  if (!problem.empty())
  {
    throw mgm::Error(AtStep(step) + problem);
  }
  if (!in.Frame.Matched)
  {
    throw mgm::Error(AtStep(step) + "the particles have no ParticleId array and their number " +
                     "changed from " + std::to_string(rest.Size()) + " at rest to " +
                     std::to_string(in.Frame.Current.Size()) +
                     "; add a ParticleId point array to the motion so particles can be matched "
                     "across frames.");
  }
  for (const std::int64_t id : in.Driving)
  {
    if (!in.Frame.Present[id])
    {
      throw mgm::Error(AtStep(step) + "particle " + std::to_string(rest.Ids[id]) +
                       " drives mesh vertices but is missing from this frame; the motion must "
                       "give every particle at every time step.");
    }
  }
  // eq. 1's omega: a particle array, else 1 for every particle
  in.Omega.clear();
  const char* omegaName = this->Method == SHAPE_MATCHING && this->ShapeMatchingWeightArrayName &&
                              *this->ShapeMatchingWeightArrayName
                            ? this->ShapeMatchingWeightArrayName
                            : nullptr;
  if (omegaName)
  {
    vtkDataArray* omega = particleSet->GetPointData()->GetArray(omegaName);
    if (!omega)
    {
      throw mgm::Error(std::string("the particles have no point array named '") + omegaName +
                       "' (ShapeMatchingWeightArrayName); name one of their arrays, or leave it "
                       "empty for omega = 1.");
    }
    problem = mgm::vtk::ReadOmega(omega, omegaName, in.Frame, rest.Size(), in.Omega);
    if (!problem.empty())
    {
      throw mgm::Error(problem);
    }
  }
}

bool vtkMGMMotionMap::MoveNodes(vtkInformation* request,
  vtkUnstructuredGrid* input,
  const Inputs& in,
  const mgm::MotionParameters& parameters,
  double* movedNodes,
  double* displacements,
  bool& displaced)
{
  // The mapping of a reference shape (paper 4.2): the rest shape, built once; or, with
  // the previous-frame reference, the frame before, every frame.
  displaced = false;
  const auto numberOfNodes = static_cast<std::size_t>(input->GetNumberOfPoints());
  const mgm::Association nodeParticles{ in.Ids.data(), numberOfNodes, in.Width };
  const double* omega = in.Omega.empty() ? nullptr : in.Omega.data();
  const double* aligned = in.Frame.Aligned.data();
  // the fallbacks follow from the setting and the particles at rest: said once, when the
  // mapping is built, as information (kept for GetNumberOfFallbacks / GetFallbackReason)
  auto warn = [&](const mgm::MotionFunction& mapping)
  {
    this->NumberOfFallbacks = static_cast<vtkIdType>(mapping.Fallbacks());
    this->FallbackReason = mapping.FallbackReason();
    if (mapping.Fallbacks() > 0)
    {
      vtkLogF(INFO,
        "MGM Motion Map: %zu vertices or clusters use the fallback; the first: %s.",
        mapping.Fallbacks(),
        mapping.FallbackReason().c_str());
    }
  };
  Cache& cache = *this->Mapping;
  const bool previous =
    this->Reference == PREVIOUS && !cache.Steps.empty() && cache.TargetIndex > 0;
  if (!previous)
  {
    if (cache.Input != input || cache.InputTime < input->GetMTime() ||
        cache.ParameterTime < this->GetMTime())
    {
      cache.Input = nullptr;
      this->ReportProgress(0.1);
      cache.Rest.Build(parameters,
        nodeParticles,
        in.RestNodes.data(),
        in.Rest.Points.data(),
        in.Rest.Size(),
        omega);
      warn(cache.Rest);
      cache.Input = input;
      cache.InputTime = input->GetMTime();
      cache.ParameterTime = this->GetMTime();
    }
    // from the rest nodes: the displacements come in the same pass
    cache.Rest.Apply(in.RestNodes.data(),
      numberOfNodes,
      in.Rest.Points.data(),
      aligned,
      movedNodes,
      displacements);
    displaced = true;
    return true;
  }
  // eq. 2: x^{t+1} = x^t + D(x^t), D from the particles' displacement between t and t+1
  const bool valid = cache.PreviousIndex >= 0 && cache.PreviousIndex <= cache.TargetIndex &&
                     cache.PreviousInput == input && cache.PreviousInputTime >= input->GetMTime() &&
                     cache.PreviousParameterTime >= this->GetMTime();
  if (!valid)
  {
    cache.PreviousIndex = 0;
    cache.PreviousNodes = in.RestNodes;
    cache.PreviousParticles = in.Rest.Points;
    cache.PreviousInput = input;
    cache.PreviousInputTime = input->GetMTime();
    cache.PreviousParameterTime = this->GetMTime();
  }
  if (cache.RequestedIndex == cache.PreviousIndex + 1)
  {
    this->ReportProgress(
      static_cast<double>(cache.RequestedIndex) / static_cast<double>(cache.TargetIndex + 1));
    mgm::MotionFunction step;
    step.Build(parameters,
      nodeParticles,
      cache.PreviousNodes.data(),
      cache.PreviousParticles.data(),
      in.Rest.Size(),
      omega);
    if (cache.PreviousIndex == 0)
    {
      warn(step);
    }
    step.Apply(cache.PreviousNodes.data(),
      numberOfNodes,
      cache.PreviousParticles.data(),
      aligned,
      movedNodes);
    cache.PreviousNodes.assign(movedNodes, movedNodes + 3 * numberOfNodes);
    cache.PreviousParticles = in.Frame.Aligned;
    cache.PreviousIndex = cache.RequestedIndex;
  }
  if (cache.PreviousIndex < cache.TargetIndex)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return false; // the next step, on the next pass
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  std::copy(cache.PreviousNodes.begin(), cache.PreviousNodes.end(), movedNodes);
  return true;
}

int vtkMGMMotionMap::Execute(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double step = 0.0;
  if (mgm::vtk::SnapToTimeStep(particlesInfo, this->RequestedStep, step))
  {
    int result = 0;
    if (!this->InputsArrived(request, inputVector, step, false, result))
    {
      return result;
    }
  }
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPointSet* particleSet = vtkPointSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  std::string problem = mgm::vtk::CheckRequestedTime(outputVector->GetInformationObject(0));
  if (problem.empty())
  {
    problem = mgm::CheckFinite({ { "Beta", this->Beta },
      { "the kernel's ShapeParameter", this->Kernel ? this->Kernel->GetShapeParameter() : 1.0 } });
  }
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  Inputs& in = *this->Known;
  this->ReadRest(input, in);
  this->ReadFrame(particleSet, step, in);
  if (this->Kernel && this->Kernel->IsDecreasing() &&
      (this->Method == WEIGHTED_MEAN || this->Method == RBF))
  {
    CheckKernelScale(this->Kernel->GetShapeParameter(), in.Rest.Points);
  }

  mgm::MotionRecord record;
  record.Parameters.Method = static_cast<mgm::MotionMethod>(this->Method);
  record.Parameters.Kernel = mgm::vtk::CoreKernel(this->Kernel);
  record.Parameters.AffineTerm = this->PolynomialTerm;
  record.Parameters.Mode = static_cast<mgm::ShapeMatchingMode>(this->ShapeMatchingMode);
  record.Parameters.Beta = this->Beta;
  record.PreviousReference = this->Reference == PREVIOUS;
  if (!in.Omega.empty())
  {
    record.WeightArray = this->ShapeMatchingWeightArrayName;
  }
  const vtkIdType numberOfNodes = input->GetNumberOfPoints();
  Cache& cache = *this->Mapping;
  const bool reuse =
    cache.Moved && cache.Displacement && cache.Moved->GetNumberOfPoints() == numberOfNodes &&
    // the executive emptied the output: the cache holds them alone
    cache.Moved->GetReferenceCount() == 1 && cache.Moved->GetData()->GetReferenceCount() == 1 &&
    cache.Displacement->GetReferenceCount() == 1 &&
    cache.Displacement->GetNumberOfTuples() == numberOfNodes;
  if (!reuse)
  {
    vtkNew<vtkDoubleArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetNumberOfTuples(numberOfNodes);
    cache.Moved = vtkSmartPointer<vtkPoints>::New();
    cache.Moved->SetData(xyz);
    cache.Displacement = vtkSmartPointer<vtkDoubleArray>::New();
    cache.Displacement->SetName(mgm::vtk::DisplacementName);
    cache.Displacement->SetNumberOfComponents(3);
    cache.Displacement->SetNumberOfTuples(numberOfNodes);
  }
  vtkPoints* moved = cache.Moved;
  vtkDoubleArray* displacement = cache.Displacement;
  double* movedNodes = vtkDoubleArray::SafeDownCast(moved->GetData())->GetPointer(0);
  bool displaced = false; // MGM_Displacement written with the moved nodes
  try
  {
    if (!this->MoveNodes(request,
          input,
          in,
          record.Parameters,
          movedNodes,
          displacement->GetPointer(0),
          displaced))
    {
      return 1; // the next step of the previous-frame reference, on the next pass
    }
  }
  catch (const mgm::Error&)
  {
    this->Mapping->Input = nullptr;
    this->Mapping->PreviousIndex = -1;
    throw;
  }

  // the output: the input with the moved points, MGM_Displacement and the motion record
  if (!displaced)
  {
    mgm::Difference(movedNodes,
      in.RestNodes.data(),
      3 * static_cast<std::size_t>(numberOfNodes),
      displacement->GetPointer(0));
  }
  moved->GetData()->Modified();
  moved->Modified();
  displacement->Modified();
  output->ShallowCopy(input);
  output->SetPoints(moved);
  output->GetPointData()->AddArray(displacement);
  mgm::vtk::WriteMotionRecord(record, output->GetFieldData());
  if (record.Parameters.Kernel.Type == mgm::KernelType::Custom)
  {
    output->GetInformation()->Set(KERNEL(), this->Kernel);
  }
  else
  {
    output->GetInformation()->Remove(KERNEL());
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }
  return 1;
}

void vtkMGMMotionMap::ForgetPartialWork()
{
  this->Mapping->Input = nullptr;
  this->Mapping->PreviousIndex = -1;
}

void vtkMGMMotionMap::SetShapeMatchingWeightArrayName(const char* name)
{
  vtkSetStringBodyMacro(ShapeMatchingWeightArrayName, mgm::vtk::ArrayName(name));
}

void vtkMGMMotionMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* methods[] = {
    "Translation", "Mean", "WeightedMean", "Barycentric", "RBF", "ShapeMatching"
  };
  static const char* fits[] = { "Rigid", "Linear", "Quadratic" };
  os << indent << "Method: " << methods[this->Method] << "\n";
  os << indent << "Kernel: ";
  if (this->Kernel)
  {
    os << this->Kernel->GetClassName() << " (shape parameter " << this->Kernel->GetShapeParameter()
       << ")\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "PolynomialTerm: " << this->PolynomialTerm << "\n";
  os << indent << "ShapeMatchingMode: " << fits[this->ShapeMatchingMode] << ", Beta: " << this->Beta
     << "\n";
  os << indent << "ShapeMatchingWeightArrayName: "
     << (this->ShapeMatchingWeightArrayName ? this->ShapeMatchingWeightArrayName : "(none)")
     << "\n";
  os << indent << "Reference: " << (this->Reference == INITIAL ? "Initial" : "Previous") << "\n";
}
