// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMFlood.h"

#include "MGMGeometry.h"

#include "MGMCellGraph.h"
#include "MGMError.h"
#include "MGMGeometricFlood.h"
#include "MGMTopologicalFlood.h"
#include "MGMValidation.h"
#include "vtkMGMMeshTopology.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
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
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkMGMFlood);

namespace
{
/// Roots of every particle's flood (paper 4.1.1, "initial relationship").
struct RootFinder
{
  vtkUnstructuredGrid* Mesh;
  const mgm::vtk::MeshTopology& Topology;
  const std::vector<double>& Nodes; ///< node positions
  int NodeDimension;
  bool Hybrid;

  std::vector<std::vector<mgm::FloodRoot>> Find(const mgm::vtk::Particles& particles,
    int mode,
    int numberOfRoots,
    std::vector<std::int64_t>& outside) const
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Nodes.size() / 3);
    vtkNew<vtkDoubleArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(n);
    std::copy(this->Nodes.begin(), this->Nodes.end(), coordinates->GetPointer(0));
    vtkNew<vtkPoints> nodePoints;
    nodePoints->SetData(coordinates);
    vtkNew<vtkPolyData> nodeSet;
    nodeSet->SetPoints(nodePoints);
    vtkNew<vtkStaticPointLocator> nodeLocator;
    nodeLocator->SetDataSet(nodeSet);
    nodeLocator->BuildLocator();
    vtkNew<vtkStaticCellLocator> cellLocator;
    std::vector<std::int64_t> volumeOfCell;
    if (mode == vtkMGMFlood::ENCLOSING_CELL)
    {
      cellLocator->SetDataSet(this->Mesh);
      cellLocator->BuildLocator();
      volumeOfCell.assign(this->Mesh->GetNumberOfCells(), -1);
      for (std::size_t v = 0; v < this->Topology.CellIds.size(); ++v)
      {
        volumeOfCell[this->Topology.CellIds[v]] = static_cast<std::int64_t>(v);
      }
    }
    vtkNew<vtkIdList> found;
    std::vector<std::vector<mgm::FloodRoot>> roots(particles.Size());
    for (std::size_t p = 0; p < particles.Size(); ++p)
    {
      double x[3] = {
        particles.Points[3 * p], particles.Points[3 * p + 1], particles.Points[3 * p + 2]
      };
      found->Reset();
      if (mode == vtkMGMFlood::ENCLOSING_CELL)
      {
        const vtkIdType cell = cellLocator->FindCell(x);
        const std::int64_t volume = cell >= 0 ? volumeOfCell[cell] : -1;
        if (volume < 0)
        {
          outside.push_back(static_cast<std::int64_t>(p));
        }
        else if (this->NodeDimension == 3)
        {
          found->InsertNextId(volume);
        }
        else
        {
          for (std::int64_t id : this->Topology.Cells.CellPoints(volume))
          {
            found->InsertNextId(id);
          }
        }
      }
      if (found->GetNumberOfIds() == 0)
      {
        const int k = mode == vtkMGMFlood::NEAREST_VERTICES ? numberOfRoots : 1;
        nodeLocator->FindClosestNPoints(std::min<vtkIdType>(k, n), x, found);
      }
      for (vtkIdType i = 0; i < found->GetNumberOfIds(); ++i)
      {
        const std::int64_t node = found->GetId(i);
        const double* y = &this->Nodes[3 * node];
        const double d = mgm::Distance(x, y);
        roots[p].push_back({ node, this->Hybrid ? d : 0.0 });
      }
    }
    return roots;
  }
};

/// A one-component node array: point data for vertex nodes, cell data (volumes) for volume nodes.
std::string ReadNodeArray(vtkUnstructuredGrid* mesh,
  const char* name,
  int nodeDimension,
  const mgm::vtk::MeshTopology& topology,
  std::vector<double>& values)
{
  vtkDataArray* array =
    nodeDimension == 0 ? mesh->GetPointData()->GetArray(name) : mesh->GetCellData()->GetArray(name);
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return std::string("there is no one-component ") + (nodeDimension == 0 ? "point" : "cell") +
           " array named '" + name + "' on the mesh; name an array of the nodes (" +
           (nodeDimension == 0 ? "point data for vertex nodes" : "cell data for volume nodes") +
           ").";
  }
  const std::string shape = mgm::vtk::CheckArrayShape(array,
    std::string("the node weight array '") + name + "'",
    nodeDimension == 0 ? mesh->GetNumberOfPoints() : mesh->GetNumberOfCells(),
    1);
  if (!shape.empty())
  {
    return shape;
  }
  if (nodeDimension == 0)
  {
    values.resize(array->GetNumberOfTuples());
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      values[i] = array->GetComponent(i, 0);
    }
  }
  else
  {
    values.resize(topology.CellIds.size());
    for (std::size_t v = 0; v < values.size(); ++v)
    {
      values[v] = array->GetComponent(topology.CellIds[v], 0);
    }
  }
  return std::string();
}
} // namespace

vtkMGMFlood::vtkMGMFlood()
  : vtkMGMStage("MGM Flood", REST)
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

int vtkMGMFlood::Execute(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPointSet* particleSet = vtkPointSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);

  std::string problem = mgm::vtk::CheckVolumetricMesh(mesh);
  mgm::vtk::Particles particles;
  std::vector<double> points;
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractParticles(particleSet, "particles at rest", particles);
  }
  if (problem.empty())
  {
    problem = mgm::vtk::ExtractPoints(mesh, points);
  }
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
    vtkErrorMacro("MGM Flood: " << problem);
    return 0;
  }

  const bool vertexNodes = this->NodeDimension == 0;
  const bool topological = this->Metric != GEOMETRIC;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  mgm::vtk::MeshTopology topology;
  try
  {
    topology = mgm::vtk::ExtractMeshTopology(mesh, points);
  }
  catch (const mgm::Error& e)
  {
    vtkErrorMacro("MGM Flood: " << e.what());
    return 0;
  }
  const std::vector<double>& nodes = vertexNodes ? points : topology.Centroids;
  const std::size_t numberOfNodes = nodes.size() / 3;
  // a node cannot keep more particles than there are: K beyond that only pads with -1
  const int K = static_cast<int>(std::min<std::size_t>(
    static_cast<std::size_t>(this->MaximumNumberOfParticles), particles.Size()));
  // ids and weights here and in the output arrays: 4 x 8 bytes per (node, particle)
  problem = mgm::CheckMemory(32.0 * static_cast<double>(numberOfNodes) * K,
    "keeping " + std::to_string(K) + " particles for each of the " + std::to_string(numberOfNodes) +
      " nodes",
    "lower MaximumNumberOfParticles");
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Flood: " << problem);
    return 0;
  }
  std::vector<std::int64_t> ids(numberOfNodes * K);
  std::vector<double> weights(numberOfNodes * K);
  mgm::FloodParameters parameters;
  parameters.MaximumNumberOfParticles = K;
  parameters.Cutoff = this->Cutoff;
  mgm::Graph graph;
  mgm::FloodCosts costs;
  std::vector<std::vector<mgm::FloodRoot>> roots;
  try
  {
    if (topological)
    {
      graph = mgm::BuildCellGraph(topology.Cells, this->NodeDimension, this->ArcDimension);
      if (this->Metric == HYBRID)
      {
        std::vector<double> values;
        if (this->ArcWeightArrayName && *this->ArcWeightArrayName)
        {
          problem =
            ReadNodeArray(mesh, this->ArcWeightArrayName, this->NodeDimension, topology, values);
          costs.Arcs = problem.empty() ? mgm::ArcMeans(graph, values.data()) : costs.Arcs;
        }
        else
        {
          costs.Arcs = mgm::ArcLengths(graph, nodes.data());
        }
        if (problem.empty() && this->NodeWeightArrayName && *this->NodeWeightArrayName)
        {
          problem = ReadNodeArray(
            mesh, this->NodeWeightArrayName, this->NodeDimension, topology, costs.Nodes);
        }
        if (!problem.empty())
        {
          throw mgm::Error(problem);
        }
      }
      timer->StopTimer();
      this->GraphTime = timer->GetElapsedTime();
      timer->StartTimer();
      std::vector<std::int64_t> outside;
      const RootFinder finder{ mesh, topology, nodes, this->NodeDimension, this->Metric == HYBRID };
      roots = finder.Find(particles, this->RootMode, this->NumberOfRoots, outside);
      if (!outside.empty())
      {
        std::ostringstream names;
        for (std::size_t i = 0; i < std::min<std::size_t>(outside.size(), 10); ++i)
        {
          names << (i ? ", " : "") << particles.Ids[outside[i]];
        }
        vtkWarningMacro("MGM Flood: " << outside.size()
                                      << " particle(s) lie in no volume of the mesh ("
                                      << names.str() << (outside.size() > 10 ? ", ..." : "")
                                      << "); their root is their nearest node.");
      }
      mgm::TopologicalFlood(graph, costs, roots, parameters, ids.data(), weights.data());
    }
    else
    {
      this->GraphTime = 0.0;
      timer->StartTimer();
      mgm::GeometricFlood(nodes.data(),
        numberOfNodes,
        particles.Points.data(),
        particles.Size(),
        parameters,
        ids.data(),
        weights.data());
    }
  }
  catch (const mgm::Error& e)
  {
    vtkErrorMacro("MGM Flood: " << e.what());
    return 0;
  }
  timer->StopTimer();
  this->FloodTime = timer->GetElapsedTime();

  // Nodes no particle reaches: say how many, and in how many components without particles.
  std::size_t unreached = 0;
  for (std::size_t v = 0; v < numberOfNodes; ++v)
  {
    unreached += ids[v * K] < 0;
  }
  if (unreached > 0)
  {
    std::ostringstream where;
    if (topological)
    {
      std::int64_t components = 0;
      const std::vector<std::int64_t> label = mgm::ConnectedComponents(graph, components);
      std::vector<char> rooted(components, 0);
      for (const auto& particleRoots : roots)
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
    vtkWarningMacro("MGM Flood: " << unreached << " of " << numberOfNodes
                                  << " nodes are reached by no particle" << where.str()
                                  << (this->Cutoff >= 0 ? " (or lie beyond the cut-off)" : "")
                                  << "; MGM Filter's Unreached setting decides how they move.");
  }

  // Figure 3's view: the whole weight field of one particle.
  std::vector<double> field;
  if (this->WeightParticleId >= 0)
  {
    std::size_t p = 0;
    while (p < particles.Size() && particles.Ids[p] != this->WeightParticleId)
    {
      ++p;
    }
    if (p == particles.Size())
    {
      vtkWarningMacro("MGM Flood: WeightParticleId "
                      << this->WeightParticleId << " is not a particle id; no MGM_ParticleWeight.");
    }
    else if (topological)
    {
      field = mgm::SingleParticleFlood(graph, costs, roots[p]);
    }
    else
    {
      field.resize(numberOfNodes);
      for (std::size_t v = 0; v < numberOfNodes; ++v)
      {
        const double* x = &nodes[3 * v];
        const double* y = &particles.Points[3 * p];
        field[v] = mgm::Distance(x, y);
      }
    }
  }

  // Package: ParticleId values, on point data (vertices) or cell data (volumes).
  const vtkIdType tuples = vertexNodes ? mesh->GetNumberOfPoints() : mesh->GetNumberOfCells();
  vtkNew<vtkIdTypeArray> idArray;
  idArray->SetName(mgm::vtk::FloodIdsName);
  idArray->SetNumberOfComponents(K);
  idArray->SetNumberOfTuples(tuples);
  idArray->Fill(-1);
  vtkNew<vtkDoubleArray> weightArray;
  weightArray->SetName(mgm::vtk::FloodWeightsName);
  weightArray->SetNumberOfComponents(K);
  weightArray->SetNumberOfTuples(tuples);
  weightArray->Fill(-1.0);
  vtkNew<vtkDoubleArray> fieldArray;
  fieldArray->SetName(mgm::vtk::ParticleWeightName);
  fieldArray->SetNumberOfTuples(tuples);
  fieldArray->Fill(-1.0);
  for (std::size_t v = 0; v < numberOfNodes; ++v)
  {
    const vtkIdType tuple = vertexNodes ? static_cast<vtkIdType>(v) : topology.CellIds[v];
    for (int k = 0; k < K; ++k)
    {
      const std::int64_t j = ids[v * K + k];
      idArray->SetTypedComponent(tuple, k, j < 0 ? -1 : particles.Ids[j]);
      weightArray->SetTypedComponent(tuple, k, weights[v * K + k]);
    }
    if (!field.empty())
    {
      fieldArray->SetValue(tuple, std::isfinite(field[v]) ? field[v] : -1.0);
    }
  }

  output->ShallowCopy(mesh);
  vtkDataSetAttributes* attributes = vertexNodes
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
  mgm::vtk::WriteRestParticles(particles, fieldData);
  output->SetFieldData(fieldData);
  output->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
  return 1;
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
