// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMFlood.h"
#include "vtkMGMFloodState.h"

#include "MGMGeometry.h"

#include "MGMCellGraph.h"
#include "MGMError.h"
#include "MGMGeometricFlood.h"
#include "MGMTopologicalFlood.h"
#include "MGMValidation.h"
#include "vtkMGMMeshTopology.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"
#include "vtkMGMRootFinder.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkMGMFlood);

vtkMGMFlood::vtkMGMFlood()
  : vtkMGMStage("MGM Flood", REST)
  , Meshes(new MeshCache)
{
}

vtkMGMFlood::~vtkMGMFlood()
{
  this->SetArcWeightArrayName(nullptr);
  this->SetNodeWeightArrayName(nullptr);
}

void vtkMGMFlood::SetNumberOfRoots(int k)
{
  if (k < 1)
  {
    vtkWarningMacro("NumberOfRoots " << k << " is below 1: using 1 (each particle needs a root).");
    k = 1;
  }
  if (k != this->NumberOfRoots)
  {
    this->NumberOfRoots = k;
    this->Modified();
  }
}

void vtkMGMFlood::SetMaximumNumberOfParticles(int k)
{
  if (k < 1)
  {
    vtkWarningMacro("MaximumNumberOfParticles "
                    << k << " is below 1: using 1 (each node keeps at least one particle).");
    k = 1;
  }
  if (k != this->MaximumNumberOfParticles)
  {
    this->MaximumNumberOfParticles = k;
    this->Modified();
  }
}

void vtkMGMFlood::PrepareMesh(vtkUnstructuredGrid* mesh, bool piece)
{
  MeshCache& cache = *this->Meshes;
  if (cache.Mesh == mesh && mesh && cache.MeshTime == mesh->GetMTime())
  {
    return;
  }
  // the points' and cells' storage is kept and refilled: a new mesh of the same size
  // (an upstream change) allocates nothing
  cache.Mesh = nullptr;
  cache.GraphNodeDimension = cache.GraphArcDimension = -1;
  cache.Graph = mgm::Graph();
  cache.Roots[0].reset();
  cache.Roots[1].reset();
  const bool empty = piece && mesh && mesh->GetNumberOfCells() == 0;
  std::string problem = empty ? std::string() : mgm::vtk::CheckVolumetricMesh(mesh);
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractPoints(mesh, cache.Points);
  }
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  mgm::vtk::ExtractMeshTopology(mesh, cache.Topology);
  // a piece's global ids: needed only when several pieces hold cells (Execute decides)
  cache.SharedKnown = false;
  cache.PieceProblem = piece ? mgm::vtk::ReadGlobalIds(mesh, cache.Piece) : std::string();
  if (piece && cache.PieceProblem.empty())
  {
    cache.PieceProblem = mgm::vtk::ReadVolumeGlobalIds(mesh, cache.Topology.CellIds, cache.Piece);
  }
  cache.Mesh = mesh;
  cache.MeshTime = mesh->GetMTime();
}

void vtkMGMFlood::ReadInputs(vtkPointSet* particleSet, Run& run) const
{
  run.Points = &this->Meshes->Points;
  run.Topology = &this->Meshes->Topology;
  std::string problem = mgm::vtk::ExtractParticles(particleSet, "particles at rest", run.Particles);
  if (problem.empty() && this->NodeDimension != 0 && this->NodeDimension != 3)
  {
    problem = "NodeDimension is " + std::to_string(this->NodeDimension) +
              ": nodes are vertices (0) or volumes (3).";
  }
  if (problem.empty())
  {
    problem = mgm::CheckFinite({ { "Cutoff", this->Cutoff } });
  }
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  run.VertexNodes = this->NodeDimension == 0;
  run.Topological = this->Metric != GEOMETRIC;
  run.Nodes = run.VertexNodes ? run.Points : &this->Meshes->Topology.Centroids(*run.Points);
  run.NumberOfNodes = run.Nodes->size() / 3;
  // a node cannot keep more particles than there are: K beyond that only pads with -1
  run.K = static_cast<int>(std::min<std::size_t>(
    static_cast<std::size_t>(this->MaximumNumberOfParticles), run.Particles.Size()));
  // ids and weights here and in the output arrays: 4 x 8 bytes per (node, particle)
  problem = mgm::CheckMemory(32.0 * static_cast<double>(run.NumberOfNodes) * run.K,
    "keeping " + std::to_string(run.K) + " particles for each of the " +
      std::to_string(run.NumberOfNodes) + " nodes",
    "lower MaximumNumberOfParticles");
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
}

void vtkMGMFlood::FloodNodes(vtkUnstructuredGrid* mesh, Run& run, vtkMultiProcessController* pieces)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  run.IdArray = vtkSmartPointer<vtkIdTypeArray>::New();
  run.IdArray->SetName(mgm::vtk::FloodIdsName);
  run.IdArray->SetNumberOfComponents(run.K);
  run.IdArray->SetNumberOfTuples(static_cast<vtkIdType>(run.NumberOfNodes));
  run.WeightArray = vtkSmartPointer<vtkDoubleArray>::New();
  run.WeightArray->SetName(mgm::vtk::FloodWeightsName);
  run.WeightArray->SetNumberOfComponents(run.K);
  run.WeightArray->SetNumberOfTuples(static_cast<vtkIdType>(run.NumberOfNodes));
  static_assert(
    sizeof(vtkIdType) == sizeof(std::int64_t), "vtkIdType buffers read as std::int64_t");
  run.Ids = reinterpret_cast<std::int64_t*>(run.IdArray->GetPointer(0));
  run.Weights = run.WeightArray->GetPointer(0);
  mgm::FloodParameters parameters;
  parameters.MaximumNumberOfParticles = run.K;
  parameters.Cutoff = this->Cutoff;
  if (!run.Topological)
  {
    this->GraphTime = 0.0;
    mgm::GeometricFlood(run.Nodes->data(),
      run.NumberOfNodes,
      run.Particles.Points.data(),
      run.Particles.Size(),
      parameters,
      run.Ids,
      run.Weights,
      [this](double done) { this->ReportProgress(0.3 + 0.6 * done); });
    timer->StopTimer();
    this->FloodTime = timer->GetElapsedTime();
    return;
  }
  MeshCache& cache = *this->Meshes;
  this->GraphTime = 0.0; // the graph of the cache, when it holds the one asked for
  if (cache.GraphNodeDimension != this->NodeDimension ||
      cache.GraphArcDimension != this->ArcDimension)
  {
    timer->StartTimer();
    cache.GraphNodeDimension = cache.GraphArcDimension = -1;
    cache.Graph =
      mgm::BuildCellGraph(cache.Topology.Cells, this->NodeDimension, this->ArcDimension);
    cache.GraphNodeDimension = this->NodeDimension;
    cache.GraphArcDimension = this->ArcDimension;
    timer->StopTimer();
    this->GraphTime = timer->GetElapsedTime();
  }
  run.Graph = &cache.Graph;
  this->ReportProgress(0.6);
  std::string problem = this->ReadCosts(mesh, run);
  if (pieces && problem.empty() && !run.VertexNodes && run.NumberOfNodes > 0 &&
      cache.Piece.VolumeGlobalIds.empty())
  {
    problem = "the mesh is split into pieces over processes but has no global cell ids (cell "
              "data GlobalIds): a flood of volume nodes needs them to join the pieces; apply "
              "Generate Global Ids (vtkGenerateGlobalIds) after the distribution.";
  }
  if (pieces)
  {
    mgm::vtk::AgreeOnProblem(pieces, problem); // every process stops, not only this one
  }
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  timer->StartTimer();
  this->FindRoots(mesh, run, pieces);
  if (pieces)
  {
    const mgm::vtk::PieceVolumes volumes =
      run.VolumesOfPiece(this->ArcDimension, this->Metric == HYBRID);
    this->NumberOfFloods = mgm::vtk::FloodAcrossPieces(pieces,
      cache.Piece,
      run.VertexNodes ? nullptr : &volumes,
      *run.Graph,
      run.Costs,
      parameters,
      run.Roots,
      run.Ids,
      run.Weights);
  }
  else
  {
    mgm::TopologicalFlood(*run.Graph,
      run.Costs,
      run.Roots,
      parameters,
      run.Ids,
      run.Weights,
      [this](double done) { this->ReportProgress(0.6 + 0.3 * done); });
  }
  timer->StopTimer();
  this->FloodTime = timer->GetElapsedTime();
}

void vtkMGMFlood::ReportOutside(vtkUnstructuredGrid* mesh, const Run& run)
{
  // particles well outside the mesh's bounding box (5 % of its diagonal) are most often a
  // motion in other units or another place: say so once per execution
  double box[6];
  mesh->GetBounds(box);
  const double margin =
    0.05 * std::sqrt((box[1] - box[0]) * (box[1] - box[0]) + (box[3] - box[2]) * (box[3] - box[2]) +
                     (box[5] - box[4]) * (box[5] - box[4]));
  std::size_t outside = 0, first = 0;
  for (std::size_t p = 0; p < run.Particles.Size(); ++p)
  {
    const double* y = &run.Particles.Points[3 * p];
    bool out = false;
    for (int a = 0; a < 3; ++a)
    {
      out = out || y[a] < box[2 * a] - margin || y[a] > box[2 * a + 1] + margin;
    }
    if (out && outside++ == 0)
    {
      first = p;
    }
  }
  if (outside > 0)
  {
    const double* y = &run.Particles.Points[3 * first];
    vtkWarningMacro("MGM Flood: " << outside << " of " << run.Particles.Size()
                                  << " particles lie outside the mesh's bounds (the first: id "
                                  << run.Particles.Ids[first] << " at (" << y[0] << ", " << y[1]
                                  << ", " << y[2] << ")); they drive the nodes nearest to them. "
                                  << "Check that the motion and the mesh share units and place.");
  }
}

void vtkMGMFlood::ReportUnreached(const Run& run, vtkMultiProcessController* pieces, bool piece)
{
  // Nodes no particle reaches: say how many, and in how many components without particles
  // (of a split mesh: how many of all pieces, from the first process).
  std::size_t unreached = 0;
  for (std::size_t v = 0; v < run.NumberOfNodes; ++v)
  {
    unreached += run.Ids[v * run.K] < 0;
  }
  if (pieces)
  {
    unreached = static_cast<std::size_t>(mgm::vtk::SumOverPieces(pieces, unreached));
    if (pieces->GetLocalProcessId() == 0 && unreached > 0)
    {
      vtkWarningMacro(
        "MGM Flood: " << unreached << " nodes of the split mesh are reached by no "
                      << "particle; MGM Filter's Unreached setting decides how they move.");
    }
    return;
  }
  if (unreached > 0 && !piece)
  {
    std::ostringstream where;
    if (run.Topological)
    {
      std::int64_t components = 0;
      const std::vector<std::int64_t> label = mgm::ConnectedComponents(*run.Graph, components);
      std::vector<char> rooted(components, 0);
      for (const auto& particleRoots : run.Roots)
      {
        for (const mgm::FloodRoot& r : particleRoots)
        {
          rooted[label[r.Node]] = 1;
        }
      }
      const auto empty = std::count(rooted.begin(), rooted.end(), 0);
      where << "; " << empty << " of the graph's " << components
            << " connected components hold no particle root";
    }
    vtkWarningMacro("MGM Flood: " << unreached << " of " << run.NumberOfNodes
                                  << " nodes are reached by no particle" << where.str()
                                  << (this->Cutoff >= 0 ? " (or lie beyond the cut-off)" : "")
                                  << "; MGM Filter's Unreached setting decides how they move.");
  }
}

std::vector<double> vtkMGMFlood::WeightField(const Run& run, vtkMultiProcessController* pieces)
{
  // Figure 3's view: the whole weight field of one particle.
  std::vector<double> field;
  if (this->WeightParticleId >= 0)
  {
    std::size_t p = 0;
    while (p < run.Particles.Size() && run.Particles.Ids[p] != this->WeightParticleId)
    {
      ++p;
    }
    if (p == run.Particles.Size())
    {
      vtkWarningMacro("MGM Flood: WeightParticleId "
                      << this->WeightParticleId << " is not a particle id; no MGM_ParticleWeight.");
    }
    else if (run.Topological && pieces)
    {
      // the flood of that particle alone over the pieces (K = 1, no cut-off)
      std::vector<std::vector<mgm::FloodRoot>> roots(run.Particles.Size());
      roots[p] = run.Roots[p];
      mgm::FloodParameters single;
      single.MaximumNumberOfParticles = 1;
      std::vector<std::int64_t> ids(run.NumberOfNodes);
      field.resize(run.NumberOfNodes);
      const mgm::vtk::PieceVolumes volumes =
        run.VolumesOfPiece(this->ArcDimension, this->Metric == HYBRID);
      mgm::vtk::FloodAcrossPieces(pieces,
        this->Meshes->Piece,
        run.VertexNodes ? nullptr : &volumes,
        *run.Graph,
        run.Costs,
        single,
        roots,
        ids.data(),
        field.data());
      for (std::size_t v = 0; v < run.NumberOfNodes; ++v)
      {
        field[v] = ids[v] < 0 ? std::numeric_limits<double>::infinity() : field[v];
      }
    }
    else if (run.Topological)
    {
      field = mgm::SingleParticleFlood(*run.Graph, run.Costs, run.Roots[p]);
    }
    else
    {
      field.resize(run.NumberOfNodes);
      for (std::size_t v = 0; v < run.NumberOfNodes; ++v)
      {
        const double* x = &(*run.Nodes)[3 * v];
        const double* y = &run.Particles.Points[3 * p];
        field[v] = mgm::Distance(x, y);
      }
    }
  }
  return field;
}

void vtkMGMFlood::Package(vtkUnstructuredGrid* mesh,
  Run& run,
  const std::vector<double>& field,
  vtkUnstructuredGrid* output) const
{
  // Package: ParticleId values, on point data (vertices) or cell data (volumes); the
  // tuples of no node (cells that are not volumes) hold -1
  const vtkIdType tuples = run.VertexNodes ? mesh->GetNumberOfPoints() : mesh->GetNumberOfCells();
  const std::size_t K = static_cast<std::size_t>(run.K);
  vtkSmartPointer<vtkIdTypeArray> idArray = run.IdArray;
  vtkSmartPointer<vtkDoubleArray> weightArray = run.WeightArray;
  vtkNew<vtkDoubleArray> fieldArray;
  fieldArray->SetName(mgm::vtk::ParticleWeightName);
  fieldArray->SetNumberOfTuples(field.empty() ? 0 : tuples);
  fieldArray->Fill(-1.0);
  if (static_cast<std::size_t>(tuples) == run.NumberOfNodes) // node v is tuple v
  {
    for (std::size_t i = 0; i < run.NumberOfNodes * K; ++i)
    {
      run.Ids[i] = run.Ids[i] < 0 ? -1 : run.Particles.Ids[run.Ids[i]];
    }
  }
  else
  {
    idArray = vtkSmartPointer<vtkIdTypeArray>::New();
    idArray->SetName(mgm::vtk::FloodIdsName);
    idArray->SetNumberOfComponents(run.K);
    idArray->SetNumberOfTuples(tuples);
    idArray->Fill(-1);
    weightArray = vtkSmartPointer<vtkDoubleArray>::New();
    weightArray->SetName(mgm::vtk::FloodWeightsName);
    weightArray->SetNumberOfComponents(run.K);
    weightArray->SetNumberOfTuples(tuples);
    weightArray->Fill(-1.0);
    vtkIdType* idValues = idArray->GetPointer(0);
    double* weightValues = weightArray->GetPointer(0);
    for (std::size_t v = 0; v < run.NumberOfNodes; ++v)
    {
      const auto tuple = static_cast<std::size_t>(run.Topology->CellIds[v]);
      for (std::size_t k = 0; k < K; ++k)
      {
        const std::int64_t j = run.Ids[v * K + k];
        idValues[tuple * K + k] = j < 0 ? -1 : run.Particles.Ids[j];
        weightValues[tuple * K + k] = run.Weights[v * K + k];
      }
    }
  }
  for (std::size_t v = 0; v < field.size(); ++v)
  {
    const auto tuple = static_cast<std::size_t>(
      run.VertexNodes ? static_cast<vtkIdType>(v) : run.Topology->CellIds[v]);
    fieldArray->GetPointer(0)[tuple] = std::isfinite(field[v]) ? field[v] : -1.0;
  }

  output->ShallowCopy(mesh);
  vtkDataSetAttributes* attributes = run.VertexNodes
                                       ? static_cast<vtkDataSetAttributes*>(output->GetPointData())
                                       : static_cast<vtkDataSetAttributes*>(output->GetCellData());
  attributes->AddArray(idArray);
  attributes->AddArray(weightArray);
  if (!field.empty())
  {
    attributes->AddArray(fieldArray);
  }
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(mesh->GetFieldData());
  mgm::vtk::WriteRestParticles(run.Particles, fieldData);
  output->SetFieldData(fieldData);
  output->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
}

int vtkMGMFlood::Execute(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  // a piece of a split mesh: the topological floods join the pieces (collective), the
  // geometric one is local; the warnings about the whole mesh come from the first process
  vtkMultiProcessController* split =
    mgm::vtk::PiecesController(outputVector->GetInformationObject(0));
  vtkMultiProcessController* pieces = this->Metric != GEOMETRIC ? split : nullptr;
  const long long received = mgm::vtk::BytesReceived();
  // the pieces that hold cells (one: a single-file mesh read on N processes gives them all
  // to the first, and its flood is the whole mesh's: no trade, no global ids)
  const long long withCells =
    split ? mgm::vtk::SumOverPieces(split, mesh && mesh->GetNumberOfCells() > 0 ? 1 : 0) : 0;
  if (withCells > 1)
  {
    // a mesh split without global point ids: numbered here, whatever the metric, and the
    // output carries the ids to the stages that join the pieces by them (Inside Volume,
    // the tear); a mesh whole on one process needs none
    bool generated = false;
    mesh = mgm::vtk::WithGlobalIds(split, mesh, this->Meshes->Numbered, generated);
    if (generated && split->GetLocalProcessId() == 0)
    {
      vtkLogF(INFO,
        "MGM Flood: the mesh is split over processes without global point ids: numbered "
        "here (Generate Global Ids), and passed on with the output.");
    }
  }
  if (!pieces && (!mesh || mesh->GetNumberOfCells() == 0) &&
      mgm::vtk::RequestsPieces(outputVector->GetInformationObject(0)))
  {
    vtkUnstructuredGrid::GetData(outputVector, 0)->Initialize();
    return 1; // an empty piece, and no other process to join: nothing to flood
  }
  this->ReportProgress(0.0);
  this->NumberOfFloods = 1;
  Run run;
  std::string problem;
  try
  {
    this->PrepareMesh(mesh, split != nullptr);
    this->ReportProgress(0.3);
    this->ReadInputs(vtkPointSet::GetData(inputVector[1], 0), run);
  }
  catch (const mgm::Error& e)
  {
    if (!pieces)
    {
      throw;
    }
    problem = e.what(); // every process stops, not only this one
  }
  if (pieces)
  {
    mgm::vtk::AgreeOnProblem(pieces, problem);
    if (withCells <= 1) // one piece with cells: the others' floods are empty
    {
      pieces = nullptr;
    }
  }
  if (pieces)
  {
    mgm::vtk::AgreeOnProblem(pieces, this->Meshes->PieceProblem);
    // which vertices other pieces share: found again only when a piece's mesh changed (a
    // change of particles or settings floods again without it)
    MeshCache& cache = *this->Meshes;
    if (mgm::vtk::SumOverPieces(pieces, cache.SharedKnown ? 0 : 1) > 0)
    {
      mgm::vtk::FindSharedVertices(pieces, cache.Piece);
      cache.SharedKnown = true;
    }
  }
  this->FloodNodes(mesh, run, pieces);
  this->ReportProgress(0.9);
  if (!split)
  {
    this->ReportOutside(mesh, run);
  }
  this->ReportUnreached(run, pieces, split != nullptr);
  this->Package(
    mesh, run, this->WeightField(run, pieces), vtkUnstructuredGrid::GetData(outputVector, 0));
  this->BytesExchanged = static_cast<double>(mgm::vtk::BytesReceived() - received);
  return 1;
}

void vtkMGMFlood::SetArcWeightArrayName(const char* name)
{
  vtkSetStringBodyMacro(ArcWeightArrayName, mgm::vtk::ArrayName(name));
}

void vtkMGMFlood::SetNodeWeightArrayName(const char* name)
{
  vtkSetStringBodyMacro(NodeWeightArrayName, mgm::vtk::ArrayName(name));
}

void vtkMGMFlood::PrintSelf(ostream& os, vtkIndent indent)
{
  static const char* metrics[] = { "Geometric", "Topological", "Hybrid" };
  static const char* roots[] = { "NearestVertex", "NearestVertices", "EnclosingCell" };
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Metric: " << metrics[this->Metric] << "\n";
  os << indent << "NodeDimension: " << this->NodeDimension << "\n";
  os << indent << "ArcDimension: " << this->ArcDimension << "\n";
  os << indent
     << "ArcWeightArrayName: " << (this->ArcWeightArrayName ? this->ArcWeightArrayName : "(none)")
     << "\n";
  os << indent << "NodeWeightArrayName: "
     << (this->NodeWeightArrayName ? this->NodeWeightArrayName : "(none)") << "\n";
  os << indent << "RootMode: " << roots[this->RootMode] << "\n";
  os << indent << "NumberOfRoots: " << this->NumberOfRoots << "\n";
  os << indent << "MaximumNumberOfParticles: " << this->MaximumNumberOfParticles << "\n";
  os << indent << "Cutoff: " << this->Cutoff << "\n";
  os << indent << "WeightParticleId: " << this->WeightParticleId << "\n";
}
