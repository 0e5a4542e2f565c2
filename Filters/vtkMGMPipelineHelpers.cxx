// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMPipelineHelpers.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace mgm
{
namespace vtk
{
void CopyPoints(vtkPoints* points, std::vector<double>& xyz)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  xyz.resize(3 * n);
  vtkDataArray* data = points ? points->GetData() : nullptr;
  if (auto* doubles = vtkDoubleArray::SafeDownCast(data))
  {
    std::copy_n(doubles->GetPointer(0), 3 * n, xyz.data());
  }
  else if (auto* floats = vtkFloatArray::SafeDownCast(data))
  {
    std::copy_n(floats->GetPointer(0), 3 * n, xyz.data());
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->GetPoint(i, &xyz[3 * i]);
    }
  }
}

bool MatchToRest(const Particles& rest,
  const Particles& current,
  std::vector<std::int64_t>& restIndex)
{
  restIndex.assign(current.Size(), -1);
  if (!current.HasIdArray)
  {
    for (std::size_t i = 0; i < std::min(current.Size(), rest.Size()); ++i)
    {
      restIndex[i] = static_cast<std::int64_t>(i);
    }
    return current.Size() == rest.Size();
  }
  const auto indexOfId = rest.IndexOfId();
  for (std::size_t i = 0; i < current.Size(); ++i)
  {
    std::int64_t index = current.Ids[i];
    if (rest.HasIdArray)
    {
      auto found = indexOfId.find(index);
      index = found == indexOfId.end() ? -1 : found->second;
    }
    if (index >= 0 && static_cast<std::size_t>(index) < rest.Size())
    {
      restIndex[i] = index;
    }
  }
  return true;
}

std::unordered_map<std::int64_t, std::int64_t> Particles::IndexOfId() const
{
  std::unordered_map<std::int64_t, std::int64_t> index;
  if (this->HasIdArray)
  {
    index.reserve(this->Ids.size());
    for (std::size_t i = 0; i < this->Ids.size(); ++i)
    {
      index.emplace(this->Ids[i], static_cast<std::int64_t>(i));
    }
  }
  return index;
}

std::string ExtractParticles(vtkPointSet* input, const char* role, Particles& particles)
{
  const std::string what = std::string("the ") + role;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return what + " have no points: connect a particle source (a motion) with at least one "
                  "particle to port 1.";
  }
  const vtkIdType n = input->GetNumberOfPoints();
  particles.Points.resize(3 * n);
  particles.Ids.resize(n);
  vtkDataArray* idArray = input->GetPointData()->GetArray(ParticleIdArrayName);
  particles.HasIdArray = idArray && idArray->GetNumberOfComponents() == 1;
  CopyPoints(input->GetPoints(), particles.Points);
  for (vtkIdType i = 0; i < n; ++i)
  {
    particles.Ids[i] =
      particles.HasIdArray ? static_cast<std::int64_t>(idArray->GetComponent(i, 0)) : i;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* p = &particles.Points[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return what + ": particle " + std::to_string(particles.Ids[i]) + " (point " +
             std::to_string(i) + ") has a non-finite position (" + std::to_string(p[0]) + ", " +
             std::to_string(p[1]) + ", " + std::to_string(p[2]) + "); remove it or fix the motion.";
    }
  }
  if (particles.HasIdArray)
  {
    std::unordered_set<std::int64_t> seen;
    for (std::int64_t id : particles.Ids)
    {
      if (!seen.insert(id).second)
      {
        return what + ": ParticleId " + std::to_string(id) +
               " is given to two particles; ids must be unique in a frame.";
      }
    }
  }
  return std::string();
}

void WriteRestParticles(const Particles& particles, vtkFieldData* fieldData)
{
  vtkNew<vtkDoubleArray> points;
  points->SetName(RestParticlesName);
  points->SetNumberOfComponents(3);
  points->SetNumberOfTuples(static_cast<vtkIdType>(particles.Size()));
  std::copy(particles.Points.begin(), particles.Points.end(), points->GetPointer(0));
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(RestParticleIdsName);
  ids->SetNumberOfTuples(static_cast<vtkIdType>(particles.Size()));
  std::copy(particles.Ids.begin(), particles.Ids.end(), ids->GetPointer(0));
  fieldData->AddArray(points);
  fieldData->AddArray(ids);
}

void WriteMotionRecord(const MotionRecord& record, vtkFieldData* fieldData)
{
  const MotionParameters& p = record.Parameters;
  vtkNew<vtkDoubleArray> values;
  values->SetName(MotionParametersName);
  for (double v : { static_cast<double>(p.Method),
         static_cast<double>(p.Kernel.Type),
         p.Kernel.Shape,
         p.AffineTerm ? 1.0 : 0.0,
         static_cast<double>(p.Mode),
         p.Beta,
         record.PreviousReference ? 1.0 : 0.0 })
  {
    values->InsertNextValue(v);
  }
  fieldData->AddArray(values);
  fieldData->RemoveArray(MotionWeightArrayName);
  if (!record.WeightArray.empty())
  {
    vtkNew<vtkStringArray> name;
    name->SetName(MotionWeightArrayName);
    name->InsertNextValue(record.WeightArray);
    fieldData->AddArray(name);
  }
}

bool ReadMotionRecord(vtkFieldData* fieldData, MotionRecord& record)
{
  auto* values = vtkDoubleArray::SafeDownCast(fieldData->GetArray(MotionParametersName));
  if (!values || values->GetNumberOfValues() != 7)
  {
    return false;
  }
  const double* v = values->GetPointer(0);
  MotionParameters& p = record.Parameters;
  p.Method = static_cast<MotionMethod>(static_cast<int>(v[0]));
  p.Kernel.Type = static_cast<KernelType>(static_cast<int>(v[1]));
  p.Kernel.Shape = v[2];
  p.AffineTerm = v[3] != 0.0;
  p.Mode = static_cast<ShapeMatchingMode>(static_cast<int>(v[4]));
  p.Beta = v[5];
  record.PreviousReference = v[6] != 0.0;
  auto* name = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray(MotionWeightArrayName));
  record.WeightArray = name && name->GetNumberOfValues() > 0 ? name->GetValue(0) : std::string();
  return true;
}

bool ReadRestParticles(vtkFieldData* fieldData, Particles& particles)
{
  auto* points = vtkDoubleArray::SafeDownCast(fieldData->GetArray(RestParticlesName));
  auto* ids = vtkIdTypeArray::SafeDownCast(fieldData->GetArray(RestParticleIdsName));
  if (!points || !ids || points->GetNumberOfComponents() != 3 ||
      points->GetNumberOfTuples() != ids->GetNumberOfTuples())
  {
    return false;
  }
  const vtkIdType n = ids->GetNumberOfTuples();
  particles.Points.assign(points->GetPointer(0), points->GetPointer(0) + 3 * n);
  particles.Ids.assign(ids->GetPointer(0), ids->GetPointer(0) + n);
  particles.HasIdArray = false;
  for (vtkIdType i = 0; i < n && !particles.HasIdArray; ++i)
  {
    particles.HasIdArray = particles.Ids[i] != i;
  }
  return true;
}

std::string ExtractPoints(vtkPointSet* mesh, std::vector<double>& points)
{
  CopyPoints(mesh->GetPoints(), points);
  for (std::size_t i = 0; i < points.size(); i += 3)
  {
    if (!std::isfinite(points[i]) || !std::isfinite(points[i + 1]) || !std::isfinite(points[i + 2]))
    {
      return "the mesh point " + std::to_string(i / 3) +
             " has a non-finite coordinate; fix the mesh.";
    }
  }
  return std::string();
}

std::string CheckVolumetricMesh(vtkUnstructuredGrid* mesh)
{
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    return "the mesh has no cells: connect a volumetric mesh (tetrahedra, hexahedra, wedges, "
           "pyramids or polyhedra) to port 0; a surface can be filled with vtkMGMTetrahedralize.";
  }
  vtkUnsignedCharArray* types = mesh->GetDistinctCellTypesArray();
  for (vtkIdType i = 0; i < types->GetNumberOfValues(); ++i)
  {
    if (vtkCellTypes::GetDimension(types->GetValue(i)) == 3)
    {
      return std::string();
    }
  }
  return "the mesh has " + std::to_string(mesh->GetNumberOfCells()) +
         " cells and none is volumetric: the MGM maps volumetric meshes; fill a closed surface "
         "with vtkMGMTetrahedralize first.";
}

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
} // namespace vtk
} // namespace mgm

namespace mgm
{
namespace vtk
{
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

bool RestParticlesReady(vtkAlgorithm* self,
  const char* stage,
  vtkInformation* request,
  vtkInformationVector** inputVector,
  int& passes,
  int& result)
{
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  double first = 0.0;
  if (!particlesInfo || !FirstTimeStep(particlesInfo, first))
  {
    return true;
  }
  switch (CheckReceivedTime(request, particlesInfo, first, passes))
  {
    case TimeCheck::AskAgain:
      result = 1; // one more pass: another stage had the particles at its own time
      return false;
    case TimeCheck::Failed:
      vtkErrorWithObjectMacro(self,
        << stage << ": the particles on port 1 did not arrive at their first time step " << first
        << "; the particle source ignores time requests.");
      result = 0;
      return false;
    case TimeCheck::Ready:
      break;
  }
  return true;
}
} // namespace vtk
} // namespace mgm
