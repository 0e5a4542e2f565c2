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
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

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

vtkMGMMotionMap::vtkMGMMotionMap()
  : vtkMGMStage("MGM Motion Map", TEMPORAL)
  , Mapping(new Cache)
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

  vtkPointData* pd = input->GetPointData();
  auto* association = vtkIdTypeArray::SafeDownCast(pd->GetArray(mgm::vtk::ParticleIdsName));
  if (!association)
  {
    association = vtkIdTypeArray::SafeDownCast(pd->GetArray(mgm::vtk::FloodIdsName));
  }
  mgm::vtk::Particles rest;
  if (!association && input->GetCellData()->GetArray(mgm::vtk::FloodIdsName))
  {
    vtkErrorMacro("MGM Motion Map: the mapping is on volumes (the flood's NodeDimension is 3); the "
                  "motion map moves vertices: flood with NodeDimension 0 (vertices).");
    return 0;
  }
  if (!association || !mgm::vtk::ReadRestParticles(input->GetFieldData(), rest))
  {
    vtkErrorMacro("MGM Motion Map: the input has no "
                  << mgm::vtk::ParticleIdsName << " (or " << mgm::vtk::FloodIdsName
                  << ") array and rest particles: connect the output of MGM Filter "
                     "(or MGM Flood) to port 0.");
    return 0;
  }
  std::string problem = mgm::vtk::CheckRequestedTime(outputVector->GetInformationObject(0));
  if (problem.empty())
  {
    problem = mgm::CheckFinite({ { "Beta", this->Beta },
      { "the kernel's ShapeParameter", this->Kernel ? this->Kernel->GetShapeParameter() : 1.0 } });
  }
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Motion Map: " << problem);
    return 0;
  }
  mgm::vtk::Particles current;
  problem = mgm::vtk::ExtractParticles(particleSet, "particles", current);
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Motion Map at time step " << step << ": " << problem);
    return 0;
  }

  // Current positions in rest order: by ParticleId when the frame has it, else by index.
  std::vector<std::int64_t> restIndexOf; // of each current particle
  if (!mgm::vtk::MatchToRest(rest, current, restIndexOf))
  {
    vtkErrorMacro(
      "MGM Motion Map at time step "
      << step << ": the particles have no ParticleId array and their number changed from "
      << rest.Size() << " at rest to " << current.Size()
      << "; add a ParticleId point array to the motion so particles can be matched across frames.");
    return 0;
  }
  std::vector<double> aligned(rest.Points);
  std::vector<char> present(rest.Size(), 0);
  for (std::size_t i = 0; i < current.Size(); ++i)
  {
    if (restIndexOf[i] >= 0)
    {
      std::copy_n(&current.Points[3 * i], 3, &aligned[3 * restIndexOf[i]]);
      present[restIndexOf[i]] = 1;
    }
  }

  const vtkIdType numberOfNodes = input->GetNumberOfPoints();
  const int width = association->GetNumberOfComponents();
  std::vector<std::int64_t> ids;
  problem = mgm::vtk::AssociationIndices(association, nullptr, numberOfNodes, rest, ids);
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Motion Map: " << problem);
    return 0;
  }
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    if (ids[k] >= 0 && !present[ids[k]])
    {
      vtkErrorMacro("MGM Motion Map at time step "
                    << step << ": particle " << rest.Ids[ids[k]]
                    << " drives mesh vertices but is missing from this frame; the motion must give "
                       "every particle at every time step.");
      return 0;
    }
  }

  std::vector<double> restNodes;
  problem = mgm::vtk::ExtractPoints(input, restNodes);
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Motion Map: " << problem);
    return 0;
  }
  // eq. 1's omega: a particle array, else 1 for every particle
  std::vector<double> omega;
  vtkDataArray* omegaArray =
    this->ShapeMatchingWeightArrayName && this->Method == SHAPE_MATCHING
      ? particleSet->GetPointData()->GetArray(this->ShapeMatchingWeightArrayName)
      : nullptr;
  if (this->ShapeMatchingWeightArrayName && *this->ShapeMatchingWeightArrayName &&
      this->Method == SHAPE_MATCHING && !omegaArray)
  {
    vtkErrorMacro("MGM Motion Map: the particles have no point array named '"
                  << this->ShapeMatchingWeightArrayName
                  << "' (ShapeMatchingWeightArrayName); name one of their arrays, or leave it "
                     "empty for omega = 1.");
    return 0;
  }
  if (omegaArray)
  {
    problem = mgm::vtk::CheckArrayShape(omegaArray,
      std::string("the shape matching weight array '") + this->ShapeMatchingWeightArrayName + "'",
      static_cast<vtkIdType>(current.Size()),
      1);
    if (!problem.empty())
    {
      vtkErrorMacro("MGM Motion Map: " << problem);
      return 0;
    }
    omega.assign(rest.Size(), 1.0);
    for (std::size_t i = 0; i < current.Size(); ++i)
    {
      const double w = omegaArray->GetComponent(static_cast<vtkIdType>(i), 0);
      if (!(w > 0.0) || !std::isfinite(w))
      {
        vtkErrorMacro("MGM Motion Map: particle "
                      << current.Ids[i] << " has weight " << w << " in '"
                      << this->ShapeMatchingWeightArrayName
                      << "': shape matching's weights must be finite and > 0.");
        return 0;
      }
      if (restIndexOf[i] >= 0)
      {
        omega[restIndexOf[i]] = w;
      }
    }
  }

  // The mapping of a reference shape (paper 4.2): the rest shape, built once; or, with
  // the previous-frame reference, the frame before, every frame.
  const mgm::Association nodeParticles{
    ids.data(), static_cast<std::size_t>(numberOfNodes), width
  };
  mgm::MotionRecord record;
  record.Parameters.Method = static_cast<mgm::MotionMethod>(this->Method);
  record.Parameters.Kernel = mgm::vtk::CoreKernel(this->Kernel);
  record.Parameters.AffineTerm = this->PolynomialTerm;
  record.Parameters.Mode = static_cast<mgm::ShapeMatchingMode>(this->ShapeMatchingMode);
  record.Parameters.Beta = this->Beta;
  record.PreviousReference = this->Reference == PREVIOUS;
  if (omegaArray)
  {
    record.WeightArray = this->ShapeMatchingWeightArrayName;
  }
  const mgm::MotionParameters& parameters = record.Parameters;
  auto build = [&](const double* nodes, const double* particles, mgm::MotionFunction& mapping)
  {
    mapping.Build(parameters,
      nodeParticles,
      nodes,
      particles,
      rest.Size(),
      omega.empty() ? nullptr : omega.data());
  };
  auto apply = [&](const mgm::MotionFunction& mapping,
                 const double* nodes,
                 const double* particles,
                 const double* current,
                 double* moved)
  { mapping.Apply(nodes, static_cast<std::size_t>(numberOfNodes), particles, current, moved); };
  auto warn = [&](const mgm::MotionFunction& mapping)
  {
    if (mapping.Fallbacks() > 0)
    {
      vtkWarningMacro("MGM Motion Map: " << mapping.Fallbacks()
                                         << " vertices or clusters use the fallback; the first: "
                                         << mapping.FallbackReason() << ".");
    }
  };

  Cache& cache = *this->Mapping;
  vtkNew<vtkDoubleArray> movedArray;
  movedArray->SetNumberOfComponents(3);
  movedArray->SetNumberOfTuples(numberOfNodes);
  double* movedNodes = movedArray->GetPointer(0);
  try
  {
    const bool previous =
      this->Reference == PREVIOUS && !cache.Steps.empty() && cache.TargetIndex > 0;
    if (!previous)
    {
      if (cache.Input != input || cache.InputTime < input->GetMTime() ||
          cache.ParameterTime < this->GetMTime())
      {
        cache.Input = nullptr;
        build(restNodes.data(), rest.Points.data(), cache.Rest);
        warn(cache.Rest);
        cache.Input = input;
        cache.InputTime = input->GetMTime();
        cache.ParameterTime = this->GetMTime();
      }
      apply(cache.Rest, restNodes.data(), rest.Points.data(), aligned.data(), movedNodes);
    }
    else
    {
      // eq. 2: x^{t+1} = x^t + D(x^t), D from the particles' displacement between t and t+1
      const bool valid = cache.PreviousIndex >= 0 && cache.PreviousIndex <= cache.TargetIndex &&
                         cache.PreviousInput == input &&
                         cache.PreviousInputTime >= input->GetMTime() &&
                         cache.PreviousParameterTime >= this->GetMTime();
      if (!valid)
      {
        cache.PreviousIndex = 0;
        cache.PreviousNodes = restNodes;
        cache.PreviousParticles = rest.Points;
        cache.PreviousInput = input;
        cache.PreviousInputTime = input->GetMTime();
        cache.PreviousParameterTime = this->GetMTime();
      }
      if (cache.RequestedIndex == cache.PreviousIndex + 1)
      {
        mgm::MotionFunction step;
        build(cache.PreviousNodes.data(), cache.PreviousParticles.data(), step);
        if (cache.PreviousIndex == 0)
        {
          warn(step);
        }
        apply(step,
          cache.PreviousNodes.data(),
          cache.PreviousParticles.data(),
          aligned.data(),
          movedNodes);
        cache.PreviousNodes.assign(movedNodes, movedNodes + 3 * numberOfNodes);
        cache.PreviousParticles = aligned;
        cache.PreviousIndex = cache.RequestedIndex;
      }
      if (cache.PreviousIndex < cache.TargetIndex)
      {
        request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
        return 1; // the next step, on the next pass
      }
      request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
      std::copy(cache.PreviousNodes.begin(), cache.PreviousNodes.end(), movedNodes);
    }
  }
  catch (const mgm::Error& e)
  {
    vtkErrorMacro("MGM Motion Map: " << e.what());
    cache.Input = nullptr;
    cache.PreviousIndex = -1;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return 0;
  }

  vtkNew<vtkPoints> moved;
  moved->SetData(movedArray);
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName(mgm::vtk::DisplacementName);
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(numberOfNodes);
  for (vtkIdType i = 0; i < 3 * numberOfNodes; ++i)
  {
    displacement->GetPointer(0)[i] = movedNodes[i] - restNodes[i];
  }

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
