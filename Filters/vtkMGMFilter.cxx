// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMFilter.h"

#include "MGMGeometry.h"

#include "MGMError.h"
#include "MGMFilter.h"
#include "vtkMGMEnclosingVolume.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkMGMFilter);

namespace
{
/// Position of a node: the vertex, or the mean of the cell's points.
void NodePosition(vtkUnstructuredGrid* mesh, bool vertexNodes, vtkIdType node, double x[3])
{
  if (vertexNodes)
  {
    mesh->GetPoint(node, x);
    return;
  }
  vtkIdType npts;
  const vtkIdType* pts;
  mesh->GetCellPoints(node, npts, pts);
  x[0] = x[1] = x[2] = 0.0;
  for (vtkIdType i = 0; i < npts; ++i)
  {
    double p[3];
    mesh->GetPoint(pts[i], p);
    for (int k = 0; k < 3; ++k)
    {
      x[k] += p[k] / static_cast<double>(npts);
    }
  }
}

} // namespace

vtkMGMFilter::vtkMGMFilter()
  : vtkMGMStage("MGM Filter", REST, true)
{
  this->SetInfluenceArrayName("Influence");
}

vtkMGMFilter::~vtkMGMFilter()
{
  this->SetInfluenceArrayName(nullptr);
}

void vtkMGMFilter::SetCount(int count)
{
  if (count < 1)
  {
    vtkWarningMacro(
      "Count " << count << " is below 1: using 1 (each node keeps at least one particle).");
    count = 1;
  }
  if (count != this->Count)
  {
    this->Count = count;
    this->Modified();
  }
}

namespace
{
/// The paper's per-particle coefficients (4.1.2) by rest-particle index: the particles'
/// influence array when given, else 1.
std::vector<double> Coefficients(vtkPointSet* particleSet,
  const char* name,
  const mgm::vtk::Particles& rest)
{
  std::vector<double> coefficients(rest.Size(), 1.0);
  vtkDataArray* influence =
    particleSet && name ? particleSet->GetPointData()->GetArray(name) : nullptr;
  if (particleSet && name && *name && !influence && std::string(name) != "Influence")
  {
    throw mgm::Error(std::string("the particles have no point array named '") + name +
                     "' (InfluenceArrayName); name one of their arrays, or leave it empty for a "
                     "coefficient of 1 everywhere.");
  }
  if (!influence)
  {
    return coefficients;
  }
  mgm::vtk::Particles current;
  std::string problem = mgm::vtk::ExtractParticles(particleSet, "particles at rest", current);
  if (problem.empty())
  {
    problem = mgm::vtk::CheckArrayShape(influence,
      std::string("the influence array '") + name + "'",
      static_cast<vtkIdType>(current.Size()),
      1);
  }
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  std::vector<std::int64_t> restIndexOf;
  mgm::vtk::MatchToRest(rest, current, restIndexOf); // unmatched particles keep 1
  for (std::size_t i = 0; i < current.Size(); ++i)
  {
    if (restIndexOf[i] >= 0)
    {
      coefficients[restIndexOf[i]] = influence->GetComponent(static_cast<vtkIdType>(i), 0);
    }
  }
  return coefficients;
}
} // namespace

void vtkMGMFilter::FillUnreached(vtkUnstructuredGrid* input,
  bool vertexNodes,
  const mgm::vtk::Particles& rest,
  const std::vector<double>& coefficients,
  int count,
  std::int64_t* idPointer,
  double* weightPointer) const
{
  const vtkIdType numberOfNodes =
    vertexNodes ? input->GetNumberOfPoints() : input->GetNumberOfCells();
  // Nodes left without a particle.
  std::vector<vtkIdType> empty;
  for (vtkIdType node = 0; node < numberOfNodes; ++node)
  {
    const bool isNode = vertexNodes || vtkCellTypes::GetDimension(input->GetCellType(node)) == 3;
    if (isNode && idPointer[node * count] < 0)
    {
      empty.push_back(node);
    }
  }
  if (!empty.empty() && this->Unreached == UNREACHED_ERROR)
  {
    throw mgm::Error(std::to_string(empty.size()) + " node(s) have no particle (the first: " +
                     (vertexNodes ? "point " : "cell ") + std::to_string(empty[0]) +
                     "); flood further (cut-off, MaximumNumberOfParticles), choose another "
                     "filter mode, or set Unreached to Static or NearestParticle.");
  }
  if (this->Unreached == NEAREST_PARTICLE && !empty.empty())
  {
    // the nearest particle at rest by scaled distance (a grid of the particles, searched
    // around each node: MGMFilter.h)
    std::vector<double> at(3 * empty.size());
    for (std::size_t k = 0; k < empty.size(); ++k)
    {
      NodePosition(input, vertexNodes, empty[k], &at[3 * k]);
    }
    std::vector<std::int64_t> nearest(empty.size());
    std::vector<double> distance(empty.size());
    mgm::NearestScaledParticles(at.data(),
      empty.size(),
      rest.Points.data(),
      rest.Size(),
      coefficients.data(),
      nearest.data(),
      distance.data());
    for (std::size_t k = 0; k < empty.size() && rest.Size() > 0; ++k)
    {
      idPointer[empty[k] * count] = nearest[k];
      weightPointer[empty[k] * count] = distance[k];
    }
  }
}

bool vtkMGMFilter::ParticlesInsideVolumes(vtkMultiProcessController* pieces,
  vtkUnstructuredGrid* input,
  bool vertexNodes,
  const mgm::vtk::Particles& rest,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& allowed)
{
  if (pieces && mgm::vtk::SumOverPieces(pieces, input->GetNumberOfCells() > 0 ? 1 : 0) <= 1)
  {
    // one piece holds every cell (a mesh read whole on one process): it is the whole mesh
    if (input->GetNumberOfCells() == 0)
    {
      offsets.assign(1, 0);
      allowed.clear();
      return true;
    }
    pieces = nullptr;
  }
  // each particle's volume (of several holding it, the one EnclosingVolume chooses; over
  // pieces, the piece whose volume wins keeps it), then its vertices' or its own list
  mgm::vtk::EnclosingVolume enclosing(input);
  std::vector<vtkIdType> cells(rest.Size());
  std::vector<double> keys(3 * rest.Size());
  for (std::size_t p = 0; p < rest.Size(); ++p)
  {
    cells[p] = enclosing.Find(&rest.Points[3 * p], &keys[3 * p]);
  }
  mgm::vtk::PieceVertices vertices;
  if (pieces)
  {
    const std::string problem =
      vertexNodes ? mgm::vtk::ReadGlobalIds(input, vertices) : std::string();
    mgm::vtk::AgreeOnProblem(
      pieces, problem.empty() ? problem : "Inside Volume over pieces: " + problem);
    mgm::vtk::FindSharedVertices(pieces, vertices);
    const std::vector<int> owners = mgm::vtk::FirstVolumeOwners(pieces, keys);
    for (std::size_t p = 0; p < rest.Size(); ++p)
    {
      cells[p] = owners[p] == 1 ? cells[p] : -1;
    }
  }
  const vtkIdType nodes = vertexNodes ? input->GetNumberOfPoints() : input->GetNumberOfCells();
  std::vector<std::vector<std::int64_t>> lists(nodes);
  for (std::size_t p = 0; p < rest.Size(); ++p)
  {
    if (cells[p] < 0)
    {
      continue;
    }
    if (!vertexNodes)
    {
      lists[cells[p]].push_back(static_cast<std::int64_t>(p));
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    input->GetCellPoints(cells[p], npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      lists[pts[i]].push_back(static_cast<std::int64_t>(p));
    }
  }
  for (auto& list : lists)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  if (pieces)
  {
    mgm::vtk::UniteSharedLists(pieces, vertices, lists);
  }
  offsets.assign(1, 0);
  allowed.clear();
  for (const auto& list : lists)
  {
    allowed.insert(allowed.end(), list.begin(), list.end());
    offsets.push_back(static_cast<std::int64_t>(allowed.size()));
  }
  const long long kept = pieces ? mgm::vtk::SumOverPieces(pieces, allowed.size())
                                : static_cast<long long>(allowed.size());
  if (kept == 0)
  {
    this->ReportError("Inside Volume keeps the particles inside the volumes around each node, "
                      "but none of the " +
                      std::to_string(rest.Size()) +
                      " particles lies inside a volume of the mesh at rest; move the "
                      "particles into the mesh or choose another mode (Count, Nearest).");
    return false;
  }
  return true;
}

int vtkMGMFilter::Fail(const std::string& problem)
{
  this->ReportError(problem); // over pieces, every process learns it (vtkMGMStage)
  return 0;
}

int vtkMGMFilter::JoinPieces(vtkMultiProcessController* pieces,
  vtkUnstructuredGrid* input,
  vtkPointSet* particles)
{
  // the collective steps of Execute, in its order, with nothing of this empty piece (the
  // particles at rest from port 1 when the piece carries none: the volumes' trade has
  // one entry per particle)
  if (this->Mode == INSIDE_VOLUME)
  {
    mgm::vtk::Particles rest;
    if (!mgm::vtk::ReadRestParticles(input->GetFieldData(), rest))
    {
      const std::string problem = mgm::vtk::ExtractParticles(particles, "particles", rest);
      if (!problem.empty())
      {
        throw mgm::Error(problem);
      }
    }
    std::vector<std::int64_t> offsets, allowed;
    if (!this->ParticlesInsideVolumes(pieces, input, true, rest, offsets, allowed))
    {
      return 0;
    }
  }
  mgm::vtk::LabelClustersOfAllPieces(pieces, nullptr, 0, 1, nullptr);
  return 1;
}

std::string vtkMGMFilter::CheckCount(int width, std::size_t particles) const
{
  const bool counted = this->Mode == COUNT || this->Mode == AT_LEAST;
  if (counted && static_cast<std::size_t>(this->Count) > particles)
  {
    return "Count is " + std::to_string(this->Count) + " but there are only " +
           std::to_string(particles) + " particles; lower Count to at most " +
           std::to_string(particles) + ".";
  }
  if (counted && this->Count > width)
  {
    return "Count is " + std::to_string(this->Count) + " but the flood kept only " +
           std::to_string(width) +
           " particles per node; raise the flood's MaximumNumberOfParticles to at least " +
           std::to_string(this->Count) + ".";
  }
  return std::string();
}

mgm::FilterParameters vtkMGMFilter::CoreParameters() const
{
  mgm::FilterParameters parameters;
  static const mgm::FilterMode modes[] = { mgm::FilterMode::Count,
    mgm::FilterMode::Count,
    mgm::FilterMode::Interval,
    mgm::FilterMode::AtLeast,
    mgm::FilterMode::NonPlanar,
    mgm::FilterMode::InsideVolume };
  parameters.Mode = modes[this->Mode];
  parameters.Count = this->Mode == NEAREST ? 1 : this->Count;
  parameters.Low = this->Interval[0];
  parameters.High = this->Interval[1];
  parameters.Relative = this->RelativeInterval;
  return parameters;
}

vtkSmartPointer<vtkIdTypeArray> vtkMGMFilter::LabelClusters(vtkMultiProcessController* pieces,
  const mgm::vtk::Particles& rest,
  vtkIdTypeArray* ids) const
{
  const vtkIdType numberOfNodes = ids->GetNumberOfTuples();
  const int count = ids->GetNumberOfComponents();
  auto clusters = vtkSmartPointer<vtkIdTypeArray>::New();
  clusters->SetName(mgm::vtk::ClusterName);
  clusters->SetNumberOfTuples(numberOfNodes);
  static_assert(
    sizeof(vtkIdType) == sizeof(std::int64_t), "vtkIdType buffers read as std::int64_t");
  auto* idPointer = reinterpret_cast<std::int64_t*>(ids->GetPointer(0));
  auto* clusterIds = reinterpret_cast<std::int64_t*>(clusters->GetPointer(0));
  if (pieces)
  {
    mgm::vtk::LabelClustersOfAllPieces(
      pieces, idPointer, static_cast<std::size_t>(numberOfNodes), count, clusterIds);
  }
  else
  {
    mgm::LabelClusters(idPointer, static_cast<std::size_t>(numberOfNodes), count, clusterIds);
  }
  if (rest.HasIdArray)
  {
    for (vtkIdType i = 0; i < numberOfNodes * count; ++i)
    {
      idPointer[i] = idPointer[i] < 0 ? -1 : rest.Ids[idPointer[i]];
    }
  }
  return clusters;
}

int vtkMGMFilter::Execute(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  // a piece of a split mesh: the modes that look beyond a node and the cluster ids are
  // the whole mesh's (collective steps, which an empty piece joins with nothing)
  vtkMultiProcessController* pieces =
    mgm::vtk::PiecesController(outputVector->GetInformationObject(0));
  if (input->GetNumberOfCells() == 0 &&
      mgm::vtk::RequestsPieces(outputVector->GetInformationObject(0)))
  {
    output->Initialize();
    return pieces ? this->JoinPieces(pieces, input, vtkPointSet::GetData(inputVector[1], 0))
                  : 1; // alone, an empty piece is done
  }
  const bool vertexNodes = input->GetPointData()->GetArray(mgm::vtk::FloodIdsName) != nullptr;
  vtkDataSetAttributes* attributes = vertexNodes
                                       ? static_cast<vtkDataSetAttributes*>(input->GetPointData())
                                       : static_cast<vtkDataSetAttributes*>(input->GetCellData());
  auto* floodIds = vtkIdTypeArray::SafeDownCast(attributes->GetArray(mgm::vtk::FloodIdsName));
  auto* floodWeights =
    vtkDoubleArray::SafeDownCast(attributes->GetArray(mgm::vtk::FloodWeightsName));
  mgm::vtk::Particles rest;
  if (!floodIds || !floodWeights || !mgm::vtk::ReadRestParticles(input->GetFieldData(), rest))
  {
    return this->Fail(std::string("the input has no ") + mgm::vtk::FloodIdsName + " / " +
                      mgm::vtk::FloodWeightsName +
                      " arrays and rest particles: connect the output of MGM Flood to port 0.");
  }
  const int width = floodIds->GetNumberOfComponents();
  const std::string refused = this->CheckCount(width, rest.Size());
  if (!refused.empty())
  {
    return this->Fail(refused);
  }

  // Coefficients by rest-particle index, from the particles' influence array when given.
  vtkInformation* particlesInfo = inputVector[1]->GetInformationObject(0);
  const std::vector<double> coefficients = Coefficients(
    particlesInfo ? vtkPointSet::GetData(particlesInfo) : nullptr, this->InfluenceArrayName, rest);

  // ParticleId values -> rest indices for the core, and back.
  const vtkIdType numberOfNodes =
    vertexNodes ? input->GetNumberOfPoints() : input->GetNumberOfCells();
  std::vector<std::int64_t> candidates;
  const std::string problem =
    mgm::vtk::AssociationIndices(floodIds, floodWeights, numberOfNodes, rest, candidates);
  if (!problem.empty())
  {
    return this->Fail(problem);
  }
  mgm::FilterInput selection;
  selection.FloodIds = candidates.data();
  selection.FloodWeights = floodWeights->GetPointer(0);
  selection.NumberOfNodes = static_cast<std::size_t>(numberOfNodes);
  selection.FloodWidth = width;
  selection.Coefficients = coefficients.data();
  selection.NumberOfParticles = coefficients.size();
  mgm::FilterParameters parameters = this->CoreParameters();
  parameters.RestParticles = rest.Points.data();
  std::vector<std::int64_t> allowedOffsets, allowed;
  if (this->Mode == INSIDE_VOLUME)
  {
    if (!this->ParticlesInsideVolumes(pieces, input, vertexNodes, rest, allowedOffsets, allowed))
    {
      return 0;
    }
    parameters.AllowedOffsets = allowedOffsets.data();
    parameters.Allowed = allowed.data();
  }
  const int count = mgm::FilterWidth(selection, parameters);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mgm::vtk::ParticleIdsName);
  ids->SetNumberOfComponents(count);
  ids->SetNumberOfTuples(numberOfNodes);
  vtkNew<vtkDoubleArray> weights;
  weights->SetName(mgm::vtk::WeightsName);
  weights->SetNumberOfComponents(count);
  weights->SetNumberOfTuples(numberOfNodes);
  static_assert(
    sizeof(vtkIdType) == sizeof(std::int64_t), "vtkIdType buffers read as std::int64_t");
  auto* idPointer = reinterpret_cast<std::int64_t*>(ids->GetPointer(0));
  double* weightPointer = weights->GetPointer(0);
  this->ReportProgress(0.2);
  std::string failure;
  try
  {
    mgm::Select(selection, parameters, idPointer, weightPointer);
    this->FillUnreached(input, vertexNodes, rest, coefficients, count, idPointer, weightPointer);
  }
  catch (const mgm::Error& e)
  {
    failure = e.what();
  }
  if (!failure.empty())
  {
    return this->Fail(failure);
  }

  vtkSmartPointer<vtkIdTypeArray> clusters = this->LabelClusters(pieces, rest, ids);

  output->ShallowCopy(input);
  vtkDataSetAttributes* outAttributes =
    vertexNodes ? static_cast<vtkDataSetAttributes*>(output->GetPointData())
                : static_cast<vtkDataSetAttributes*>(output->GetCellData());
  outAttributes->AddArray(ids);
  outAttributes->AddArray(weights);
  outAttributes->AddArray(clusters);
  return 1;
}

void vtkMGMFilter::SetInfluenceArrayName(const char* name)
{
  vtkSetStringBodyMacro(InfluenceArrayName, mgm::vtk::ArrayName(name));
}

void vtkMGMFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  static const char* modes[] = {
    "Nearest", "Count", "Interval", "AtLeast", "NonPlanar", "InsideVolume"
  };
  static const char* unreached[] = { "Static", "NearestParticle", "Error" };
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << modes[this->Mode] << "\n";
  os << indent << "Count: " << this->Count << "\n";
  os << indent << "Interval: " << this->Interval[0] << " " << this->Interval[1] << "\n";
  os << indent << "RelativeInterval: " << this->RelativeInterval << "\n";
  os << indent << "Unreached: " << unreached[this->Unreached] << "\n";
  os << indent
     << "InfluenceArrayName: " << (this->InfluenceArrayName ? this->InfluenceArrayName : "(none)")
     << "\n";
}
