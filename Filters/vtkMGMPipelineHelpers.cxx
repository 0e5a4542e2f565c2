// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMPipelineHelpers.h"

#include "vtkMGMKernel.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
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
#include "vtkPolyData.h"
#include "vtkSetGet.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "MGMValidation.h"

#include <omp.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <type_traits>
#include <unordered_set>

namespace mgm
{
namespace vtk
{
void CopyTuples3(vtkDataArray* data, vtkIdType n, std::vector<double>& xyz)
{
  xyz.resize(3 * n);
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
      data->GetTuple(i, &xyz[3 * i]);
    }
  }
}

void CopyPoints(vtkPoints* points, std::vector<double>& xyz)
{
  CopyTuples3(points ? points->GetData() : nullptr, points ? points->GetNumberOfPoints() : 0, xyz);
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

std::string ExtractFrame(vtkPointSet* particles, const Particles& rest, ParticleFrame& frame)
{
  const std::string problem = ExtractParticles(particles, "particles", frame.Current);
  if (!problem.empty())
  {
    return problem;
  }
  frame.Matched = MatchToRest(rest, frame.Current, frame.RestIndexOf);
  frame.Aligned = rest.Points;
  frame.Present.assign(rest.Size(), 0);
  for (std::size_t i = 0; frame.Matched && i < frame.Current.Size(); ++i)
  {
    const std::int64_t r = frame.RestIndexOf[i];
    if (r >= 0)
    {
      std::copy_n(&frame.Current.Points[3 * i], 3, &frame.Aligned[3 * r]);
      frame.Present[r] = 1;
    }
  }
  return std::string();
}

std::string ReadOmega(vtkDataArray* array,
  const std::string& name,
  const ParticleFrame& frame,
  std::size_t restSize,
  std::vector<double>& omega)
{
  const std::string problem = CheckArrayShape(array,
    "the shape matching weight array '" + name + "'",
    static_cast<vtkIdType>(frame.Current.Size()),
    1);
  if (!problem.empty())
  {
    return problem;
  }
  omega.assign(restSize, 1.0);
  for (std::size_t i = 0; frame.Matched && i < frame.Current.Size(); ++i)
  {
    const double w = array->GetComponent(static_cast<vtkIdType>(i), 0);
    if (!(w > 0.0) || !std::isfinite(w))
    {
      return "particle " + std::to_string(frame.Current.Ids[i]) + " has weight " + Number(w) +
             " in '" + name + "': shape matching's weights must be finite and > 0.";
    }
    if (frame.RestIndexOf[i] >= 0)
    {
      omega[frame.RestIndexOf[i]] = w;
    }
  }
  return std::string();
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

std::string CheckArrayShape(vtkAbstractArray* array,
  const std::string& what,
  vtkIdType tuples,
  int components)
{
  if (components > 0 && array->GetNumberOfComponents() != components)
  {
    return what + " has " + std::to_string(array->GetNumberOfComponents()) +
           " components; it needs " + std::to_string(components) + ".";
  }
  if (array->GetNumberOfTuples() != tuples)
  {
    return what + " has " + std::to_string(array->GetNumberOfTuples()) + " values for " +
           std::to_string(tuples) + " points or cells; give it one per point (or cell).";
  }
  return std::string();
}

namespace
{
template<typename T>
std::string ReadIdValues(const T* values, vtkIdType n, const std::string& what, std::int64_t* ids)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    const T v = values[i];
    bool ok;
    if (std::is_floating_point<T>::value)
    {
      ok = mgm::IdFromDouble(static_cast<double>(v), ids[i]);
    }
    else
    {
      ok = !(v < T(0)) && static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(INT64_MAX);
      ids[i] = static_cast<std::int64_t>(v);
    }
    if (!ok)
    {
      return what + " gives point " + std::to_string(i) + " the id " +
             mgm::Number(static_cast<double>(v)) +
             ": particle ids are integers from 0 (-1 marks no particle in the MGM arrays); "
             "renumber the particles.";
    }
  }
  return std::string();
}
} // namespace

std::string ReadIds(vtkDataArray* array, const std::string& what, std::vector<std::int64_t>& ids)
{
  const vtkIdType n = array->GetNumberOfTuples();
  ids.resize(n);
  if (n == 0)
  {
    return std::string();
  }
  switch (array->GetDataType())
  {
    vtkTemplateMacro(return ReadIdValues(
      static_cast<const VTK_TT*>(array->GetVoidPointer(0)), n, what, ids.data()));
    default:
      return what + " is of type " + array->GetDataTypeAsString() + "; give integer ids.";
  }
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
  vtkAbstractArray* ids = input->GetPointData()->GetAbstractArray(ParticleIdArrayName);
  particles.HasIdArray = ids != nullptr;
  if (ids)
  {
    const std::string name = std::string("the ") + ParticleIdArrayName + " array of " + what;
    auto* idArray = vtkDataArray::SafeDownCast(ids);
    std::string problem =
      idArray ? CheckArrayShape(idArray, name, n, 1) : name + " is not numeric; give integer ids.";
    if (problem.empty())
    {
      problem = ReadIds(idArray, name, particles.Ids);
    }
    if (!problem.empty())
    {
      return problem;
    }
  }
  else
  {
    particles.Ids.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      particles.Ids[i] = i;
    }
  }
  CopyPoints(input->GetPoints(), particles.Points);
  std::string problem = mgm::CheckCoordinates(particles.Points.data(),
    static_cast<std::size_t>(n),
    [&](std::size_t i)
    {
      return what + ": particle " + std::to_string(particles.Ids[i]) + " (point " +
             std::to_string(i) + ")";
    });
  if (!problem.empty())
  {
    return problem;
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

std::string AssociationIndices(vtkIdTypeArray* ids,
  vtkDoubleArray* weights,
  vtkIdType tuples,
  const Particles& rest,
  std::vector<std::int64_t>& indices)
{
  const std::string name = std::string("the association array ") + ids->GetName();
  std::string problem = CheckArrayShape(ids, name, tuples, 0);
  if (problem.empty() && ids->GetNumberOfComponents() < 1)
  {
    problem = name + " has no components.";
  }
  if (problem.empty() && weights)
  {
    problem = CheckArrayShape(weights,
      std::string("the weight array ") + weights->GetName(),
      tuples,
      ids->GetNumberOfComponents());
  }
  if (problem.empty())
  {
    static_assert(
      sizeof(vtkIdType) == sizeof(std::int64_t), "vtkIdType buffers read as std::int64_t");
    problem = mgm::IdsToIndices(reinterpret_cast<const std::int64_t*>(ids->GetPointer(0)),
      static_cast<std::size_t>(tuples) * ids->GetNumberOfComponents(),
      ids->GetNumberOfComponents(),
      rest.IndexOfId(),
      rest.Size(),
      name,
      indices);
  }
  return problem;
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

ThreadScope::ThreadScope(int threads)
{
  if (threads > 0)
  {
    this->Previous = omp_get_max_threads();
    omp_set_num_threads(threads);
  }
}

ThreadScope::~ThreadScope()
{
  if (this->Previous > 0)
  {
    omp_set_num_threads(this->Previous);
  }
}

Kernel CoreKernel(vtkMGMKernel* kernel)
{
  Kernel core;
  if (!kernel)
  {
    return core;
  }
  core.Type = static_cast<KernelType>(kernel->GetFunction());
  core.Shape = kernel->GetShapeParameter();
  if (core.Type == KernelType::Custom)
  {
    vtkSmartPointer<vtkMGMKernel> keep(kernel);
    core.Function = [keep](double r) { return keep->EvaluateFunction(r); };
    core.CustomDecreasing = kernel->IsDecreasing();
    core.CustomName = kernel->GetClassName();
  }
  return core;
}

void WriteMotionRecord(const MotionRecord& record, vtkFieldData* fieldData)
{
  const auto numbers = EncodeMotionRecord(record);
  vtkNew<vtkDoubleArray> values;
  values->SetName(MotionParametersName);
  values->SetNumberOfComponents(static_cast<int>(numbers.size()));
  for (std::size_t k = 0; k < numbers.size(); ++k)
  {
    values->SetComponentName(static_cast<vtkIdType>(k), MotionRecordFields[k]);
  }
  values->SetNumberOfTuples(1);
  std::copy(numbers.begin(), numbers.end(), values->GetPointer(0));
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
  vtkDataArray* values = fieldData->GetArray(MotionParametersName);
  if (!values)
  {
    return false;
  }
  std::vector<double> numbers(static_cast<std::size_t>(values->GetNumberOfValues()));
  for (vtkIdType k = 0; k < values->GetNumberOfValues(); ++k)
  {
    numbers[k] = values->GetComponent(
      k / values->GetNumberOfComponents(), k % values->GetNumberOfComponents());
  }
  record = DecodeMotionRecord(numbers.data(), numbers.size());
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

vtkSmartPointer<vtkStaticPointLocator> PointLocator(const std::vector<double>& xyz)
{
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size() / 3));
  std::copy(xyz.begin(), xyz.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  auto locator = vtkSmartPointer<vtkStaticPointLocator>::New();
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  return locator;
}

std::string ExtractPoints(vtkPointSet* mesh, std::vector<double>& points)
{
  CopyPoints(mesh->GetPoints(), points);
  return mgm::CheckCoordinates(points.data(),
    points.size() / 3,
    [](std::size_t i) { return "the mesh point " + std::to_string(i); });
}

std::string CheckVolumetricMesh(vtkUnstructuredGrid* mesh)
{
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    return "the mesh has no cells: connect a volumetric mesh (tetrahedra, hexahedra, wedges, "
           "pyramids or polyhedra) to port 0; a surface can be filled with vtkMGMTetrahedralize.";
  }
  vtkCellArray* cells = mesh->GetCells();
  std::string problem;
  if (cells->IsStorage64Bit())
  {
    static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit ids read as std::int64_t");
    problem = mgm::CheckConnectivity(
      reinterpret_cast<const std::int64_t*>(cells->GetOffsetsArray64()->GetPointer(0)),
      static_cast<std::size_t>(cells->GetNumberOfCells()),
      reinterpret_cast<const std::int64_t*>(cells->GetConnectivityArray64()->GetPointer(0)),
      static_cast<std::size_t>(cells->GetNumberOfConnectivityIds()),
      static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  }
  else
  {
    const auto* offsets = cells->GetOffsetsArray32()->GetPointer(0);
    const auto* connectivity = cells->GetConnectivityArray32()->GetPointer(0);
    const std::vector<std::int64_t> offsets64(offsets, offsets + cells->GetNumberOfCells() + 1);
    const std::vector<std::int64_t> connectivity64(
      connectivity, connectivity + cells->GetNumberOfConnectivityIds());
    problem = mgm::CheckConnectivity(offsets64.data(),
      offsets64.size() - 1,
      connectivity64.data(),
      connectivity64.size(),
      static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  }
  if (!problem.empty())
  {
    return problem;
  }
  // the types array itself: GetDistinctCellTypesArray costs more than the whole check
  const unsigned char* types = mesh->GetCellTypesArray()->GetPointer(0);
  std::vector<char> seen(256, 0);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (!seen[types[c]] && vtkCellTypes::GetDimension(types[c]) == 3)
    {
      return std::string();
    }
    seen[types[c]] = 1;
  }
  return "the mesh has " + std::to_string(mesh->GetNumberOfCells()) +
         " cells and none is volumetric: the MGM maps volumetric meshes; fill a closed surface "
         "with vtkMGMTetrahedralize first.";
}
} // namespace vtk
} // namespace mgm
