// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMMassInteractionSource.h"

#include "MGMError.h"
#include "MGMMassInteraction.h"
#include "MGMMassNetworks.h"
#include "MGMValidation.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellTypes.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <fstream>

vtkStandardNewMacro(vtkMGMMassInteractionSource);

vtkExecutive* vtkMGMMassInteractionSource::CreateDefaultExecutive()
{
  return vtkMGMExecutive::New();
}

static_assert(static_cast<int>(mgm::MassScenario::Shatter) == vtkMGMMassInteractionSource::SHATTER,
  "the scenarios are numbered as in Core");

struct vtkMGMMassInteractionSource::Cache
{
  vtkMTimeType BuildTime = 0;
  vtkDataSet* Mesh = nullptr;
  vtkMTimeType MeshTime = 0;
  mgm::MassNetwork Network;
  mgm::Motion Motion;
  bool Valid = false;
};

namespace
{
/// Whether x lies in a volumetric cell of the mesh (no mesh: always).
struct Inside
{
  vtkDataSet* Mesh;
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkGenericCell> Cell;
  double PCoords[3];
  double Weights[VTK_CELL_SIZE];
  double Tolerance2 = 0.0;
  explicit Inside(vtkDataSet* mesh)
    : Mesh(mesh)
  {
    if (mesh)
    {
      Locator->SetDataSet(mesh);
      Locator->BuildLocator();
      this->Tolerance2 = std::pow(1e-9 * mesh->GetLength(), 2);
    }
  }
  bool operator()(const double* x)
  {
    if (!this->Mesh)
    {
      return true;
    }
    // a small tolerance keeps the points that lie on the mesh's boundary
    double p[3] = { x[0], x[1], x[2] };
    const vtkIdType cell =
      this->Locator->FindCell(p, this->Tolerance2, this->Cell, this->PCoords, this->Weights);
    return cell >= 0 && vtkCellTypes::GetDimension(this->Mesh->GetCellType(cell)) == 3;
  }
};
} // namespace

vtkMGMMassInteractionSource::vtkMGMMassInteractionSource()
  : Simulation(new Cache)
{
  this->SetNumberOfInputPorts(1);
}

vtkMGMMassInteractionSource::~vtkMGMMassInteractionSource()
{
  this->SetNetworkFileName(nullptr);
}

int vtkMGMMassInteractionSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMGMMassInteractionSource::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  // the frames' times here and downstream: refuse a number no machine could hold
  const std::string problem = mgm::CheckMemory(8.0 * this->NumberOfOutputs,
    "the time steps of " + std::to_string(this->NumberOfOutputs) + " output frames",
    "lower NumberOfOutputs");
  if (!problem.empty())
  {
    vtkErrorMacro("MGM Mass Interaction: " << problem);
    return 0;
  }
  std::vector<double> times(this->NumberOfOutputs);
  for (int f = 0; f < this->NumberOfOutputs; ++f)
  {
    times[f] = static_cast<double>(f) * this->StepsPerOutput * this->TimeStep;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // every piece of a split pipeline gets every particle (each piece's vertices may follow any)
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkMGMMassInteractionSource::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector*)
{
  if (vtkInformation* meshInfo = inputVector[0]->GetInformationObject(0))
  {
    meshInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

namespace
{
/// The k nearest masses of every mass, through VTK's static point locator.
std::vector<std::vector<std::int64_t>> NearestMasses(const std::vector<double>& positions,
  int count)
{
  const auto locator = mgm::vtk::PointLocator(positions);
  vtkNew<vtkIdList> nearest;
  std::vector<std::vector<std::int64_t>> result(positions.size() / 3);
  for (std::size_t a = 0; a < result.size(); ++a)
  {
    locator->FindClosestNPoints(count, &positions[3 * a], nearest);
    const vtkIdType* ids = nearest->GetPointer(0);
    result[a].assign(ids, ids + nearest->GetNumberOfIds());
  }
  return result;
}
} // namespace

void vtkMGMMassInteractionSource::Simulate(vtkDataSet* mesh)
{
  Cache& cache = *this->Simulation;
  const std::string problem = mgm::CheckFinite({ { "Bounds[0]", this->Bounds[0] },
    { "Bounds[1]", this->Bounds[1] },
    { "Bounds[2]", this->Bounds[2] },
    { "Bounds[3]", this->Bounds[3] },
    { "Bounds[4]", this->Bounds[4] },
    { "Bounds[5]", this->Bounds[5] },
    { "LatticeSpacing", this->LatticeSpacing },
    { "Mass", this->Mass },
    { "Stiffness", this->Stiffness },
    { "Damping", this->Damping },
    { "BreakingElongation", this->BreakingElongation },
    { "PlasticYield", this->PlasticYield },
    { "Gravity[0]", this->Gravity[0] },
    { "Gravity[1]", this->Gravity[1] },
    { "Gravity[2]", this->Gravity[2] },
    { "Drag", this->Drag },
    { "FloorHeight", this->FloorHeight },
    { "ContactDistance", this->ContactDistance },
    { "TimeStep", this->TimeStep } });
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  mgm::MassNetwork network;
  const bool fromFile = this->NetworkFileName && *this->NetworkFileName;
  if (fromFile)
  {
    const std::string refused = mgm::CheckReadableFile(this->NetworkFileName, "the network file");
    if (!refused.empty())
    {
      throw mgm::Error(refused);
    }
    std::ifstream file(this->NetworkFileName);
    if (!file || vtksys::SystemTools::FileIsDirectory(this->NetworkFileName))
    {
      throw mgm::Error(std::string("cannot open the network file '") + this->NetworkFileName +
                       (file ? "' (it is a directory)" : "'") +
                       "; check the path: it names a text file of mass and link lines.");
    }
    try
    {
      network = mgm::ReadMassNetwork(file, this->NetworkFileName);
      if (file.bad())
      {
        throw std::ios_base::failure("an input/output error");
      }
    }
    catch (const std::ios_base::failure& e)
    {
      throw mgm::Error(std::string("cannot read the network file '") +
                       mgm::Excerpt(this->NetworkFileName, 200) + "': " + e.what() +
                       "; give a regular file.");
    }
  }
  else
  {
    mgm::MassLink prototype;
    prototype.Stiffness = this->Stiffness;
    prototype.Damping = this->Damping;
    prototype.BreakingElongation = this->BreakingElongation;
    prototype.PlasticYield = this->PlasticYield;
    double box[6];
    std::copy(this->Bounds, this->Bounds + 6, box);
    if (vtkPointSet* points = vtkPointSet::SafeDownCast(mesh))
    {
      // a NaN point would leave the bounds and the inside test meaningless
      std::vector<double> xyz;
      const std::string bad = mgm::vtk::ExtractPoints(points, xyz);
      if (!bad.empty())
      {
        throw mgm::Error("the mesh on port 0 shapes the network, but " + bad);
      }
    }
    if (mesh)
    {
      mesh->GetBounds(box);
    }
    Inside inside(mesh);
    const mgm::InsideTest isInside = [&inside](const double* x) { return inside(x); };
    if (this->Network == LATTICE)
    {
      mgm::BuildLatticeNetwork(box, this->LatticeSpacing, isInside, prototype, this->Mass, network);
    }
    else
    {
      mgm::BuildSampledNetwork(box,
        this->NumberOfSamples,
        this->NumberOfNeighbors,
        this->Seed,
        isInside,
        NearestMasses,
        prototype,
        this->Mass,
        network);
    }
    std::copy(this->Gravity, this->Gravity + 3, network.Gravity);
    network.Drag = this->Drag;
    network.Floor = this->Floor;
    network.FloorHeight = this->FloorHeight;
    network.Contact = { this->ContactDistance, this->Stiffness, this->Damping };
  }
  mgm::SimulationParameters parameters;
  parameters.TimeStep = this->TimeStep;
  parameters.StepsPerOutput = this->StepsPerOutput;
  parameters.NumberOfOutputs = this->NumberOfOutputs;
  parameters.Progress = [this](double done)
  {
    this->UpdateProgress(done);
    return !this->GetAbortExecute();
  };
  const double duration = std::max(
    1e-12, static_cast<double>(this->NumberOfOutputs - 1) * this->StepsPerOutput * this->TimeStep);
  if (!fromFile) // (a network file gives the whole model: no scenario on it)
  {
    mgm::ApplyScenario(static_cast<mgm::MassScenario>(this->Scenario),
      0.5 * this->LatticeSpacing,
      duration,
      network,
      this->NumberOfFragments,
      this->Seed);
  }
  if (network.Size() > 0)
  {
    this->StableTimeStep = mgm::StabilityBound(network);
  }
  cache.Motion = mgm::Simulate(network, parameters);
  cache.Network = std::move(network);
}

void vtkMGMMassInteractionSource::WriteFrame(vtkInformationVector* outputVector) const
{
  const Cache& cache = *this->Simulation;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double t = 0.0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    mgm::vtk::SnapToTimeStep(
      outInfo, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()), t);
  }
  const auto& times = cache.Motion.Times;
  const std::size_t frame = std::min<std::size_t>(
    std::lower_bound(times.begin(), times.end(), t) - times.begin(), times.size() - 1);
  const vtkIdType n = static_cast<vtkIdType>(cache.Network.Size());

  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  std::copy(cache.Motion.Positions[frame].begin(),
    cache.Motion.Positions[frame].end(),
    coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkDoubleArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  std::copy(cache.Motion.Velocities[frame].begin(),
    cache.Motion.Velocities[frame].end(),
    velocity->GetPointer(0));
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mgm::vtk::ParticleIdArrayName);
  ids->SetNumberOfTuples(n);
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < n; ++i)
  {
    ids->SetValue(i, i);
    vertices->InsertNextCell(1, &i);
  }
  vtkNew<vtkCellArray> lines;
  for (std::size_t k = 0; k < cache.Network.Links.size(); ++k)
  {
    if (cache.Motion.Intact[frame][k])
    {
      const vtkIdType pair[2] = { cache.Network.Links[k].A, cache.Network.Links[k].B };
      lines->InsertNextCell(2, pair);
    }
  }
  vtkNew<vtkDoubleArray> broken;
  broken->SetName("BrokenLinks");
  broken->SetNumberOfComponents(3);
  for (const mgm::BrokenLink& b : cache.Motion.Broken)
  {
    if (b.Time <= times[frame])
    {
      const double tuple[3] = { static_cast<double>(b.A), static_cast<double>(b.B), b.Time };
      broken->InsertNextTuple(tuple);
    }
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->SetPoints(points);
  output->SetVerts(vertices);
  output->SetLines(lines);
  output->GetPointData()->AddArray(ids);
  output->GetPointData()->AddArray(velocity);
  output->GetFieldData()->AddArray(broken);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), times[frame]);
}

vtkTypeBool vtkMGMMassInteractionSource::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  try
  {
    return this->Superclass::ProcessRequest(request, inputVector, outputVector);
  }
  catch (const mgm::vtk::PiecesFailure& failure)
  {
    this->Simulation->Valid = false; // simulated again at the next update
    return mgm::vtk::EndSourceStep(this, failure, outputVector);
  }
  catch (const std::exception& e)
  {
    this->Simulation->Valid = false;
    return mgm::vtk::EndSourceStep(this, "MGM Mass Interaction", e, outputVector);
  }
}

int vtkMGMMassInteractionSource::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataSet* mesh = vtkDataSet::GetData(inputVector[0], 0);
  Cache& cache = *this->Simulation;
  const vtkMTimeType meshTime = mesh ? mesh->GetMTime() : 0;
  // split into pieces over processes: the first one simulates, from the whole mesh, and
  // every process gets its motion (the same particles on every piece, simulated once)
  vtkMultiProcessController* controller =
    mgm::vtk::PiecesController(outputVector->GetInformationObject(0));
  bool stale = !cache.Valid || cache.BuildTime < this->GetMTime() || cache.Mesh != mesh ||
               cache.MeshTime != meshTime;
  if (controller)
  {
    stale = mgm::vtk::SumOverPieces(controller, stale ? 1 : 0) > 0;
  }
  if (stale)
  {
    cache.Valid = false;
    vtkSmartPointer<vtkDataSet> whole = mesh;
    if (controller && inputVector[0]->GetNumberOfInformationObjects() > 0)
    {
      whole = mgm::vtk::GatherOnFirst(controller, mesh);
    }
    bool aborted = false;
    const std::string problem = mgm::vtk::OnFirstForAll(
      controller,
      [this, &whole](bool& stopped)
      {
        try
        {
          const mgm::vtk::ThreadScope threads(this->NumberOfThreads);
          this->Simulate(whole);
        }
        catch (const mgm::Error& e)
        {
          stopped = this->GetAbortExecute() != 0;
          return std::string(e.what());
        }
        return std::string();
      },
      [this, controller] { this->ShareSimulation(controller); },
      aborted);
    if (aborted)
    {
      // stopped by the user: an empty output, the run done again next time
      vtkMGMExecutive::AcknowledgeAbort(this, request);
      return 1;
    }
    if (!problem.empty())
    {
      vtkErrorMacro("MGM Mass Interaction: " << problem);
      return 0;
    }
    cache.Valid = true;
    cache.BuildTime = this->GetMTime();
    cache.Mesh = mesh;
    cache.MeshTime = meshTime;
  }
  this->WriteFrame(outputVector);
  return 1;
}

void vtkMGMMassInteractionSource::ShareSimulation(vtkMultiProcessController* controller)
{
  // the first process's network (its links' ends) and motion, sent to the others
  Cache& cache = *this->Simulation;
  mgm::MassNetwork& network = cache.Network;
  mgm::Motion& motion = cache.Motion;
  std::vector<std::int64_t> ends, broken;
  std::vector<double> numbers{ this->StableTimeStep, static_cast<double>(network.Size()) };
  for (const mgm::MassLink& l : network.Links)
  {
    ends.insert(ends.end(), { l.A, l.B });
  }
  std::vector<double> brokenTimes;
  for (const mgm::BrokenLink& b : motion.Broken)
  {
    broken.insert(broken.end(), { b.A, b.B });
    brokenTimes.push_back(b.Time);
  }
  mgm::vtk::BroadcastFromFirst(controller, numbers);
  mgm::vtk::BroadcastFromFirst(controller, ends);
  mgm::vtk::BroadcastFromFirst(controller, broken);
  mgm::vtk::BroadcastFromFirst(controller, brokenTimes);
  mgm::vtk::BroadcastFromFirst(controller, motion.Times);
  const std::size_t frames = motion.Times.size();
  motion.Positions.resize(frames);
  motion.Velocities.resize(frames);
  motion.Intact.resize(frames);
  for (std::size_t f = 0; f < frames; ++f)
  {
    mgm::vtk::BroadcastFromFirst(controller, motion.Positions[f]);
    mgm::vtk::BroadcastFromFirst(controller, motion.Velocities[f]);
    mgm::vtk::BroadcastFromFirst(controller, motion.Intact[f]);
  }
  if (controller->GetLocalProcessId() == 0)
  {
    return;
  }
  this->StableTimeStep = numbers[0];
  network = mgm::MassNetwork();
  network.Masses.assign(static_cast<std::size_t>(numbers[1]), 0.0);
  network.Links.resize(ends.size() / 2);
  for (std::size_t k = 0; k < network.Links.size(); ++k)
  {
    network.Links[k].A = ends[2 * k];
    network.Links[k].B = ends[2 * k + 1];
  }
  motion.Broken.clear();
  for (std::size_t k = 0; k < brokenTimes.size(); ++k)
  {
    motion.Broken.push_back({ broken[2 * k], broken[2 * k + 1], brokenTimes[k] });
  }
}

void vtkMGMMassInteractionSource::PrintSelf(ostream& os, vtkIndent indent)
{
  static const char* scenarios[] = {
    "Custom", "PullApart", "Drop", "Twist", "PlasticBend", "Shatter"
  };
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scenario: " << scenarios[this->Scenario] << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Network: " << (this->Network == LATTICE ? "Lattice" : "Sampled") << "\n";
  os << indent << "NetworkFileName: " << (this->NetworkFileName ? this->NetworkFileName : "(none)")
     << "\n";
  os << indent << "Bounds: " << this->Bounds[0] << " " << this->Bounds[1] << " " << this->Bounds[2]
     << " " << this->Bounds[3] << " " << this->Bounds[4] << " " << this->Bounds[5] << "\n";
  os << indent << "LatticeSpacing: " << this->LatticeSpacing << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples
     << ", NumberOfNeighbors: " << this->NumberOfNeighbors << ", Seed: " << this->Seed << "\n";
  os << indent << "Mass: " << this->Mass << ", Stiffness: " << this->Stiffness
     << ", Damping: " << this->Damping << "\n";
  os << indent << "BreakingElongation: " << this->BreakingElongation
     << ", PlasticYield: " << this->PlasticYield << "\n";
  os << indent << "Gravity: " << this->Gravity[0] << " " << this->Gravity[1] << " "
     << this->Gravity[2] << "\n";
  os << indent << "Drag: " << this->Drag << "\n";
  os << indent << "Floor: " << this->Floor << " at " << this->FloorHeight << "\n";
  os << indent << "ContactDistance: " << this->ContactDistance
     << ", NumberOfFragments: " << this->NumberOfFragments << "\n";
  os << indent << "TimeStep: " << this->TimeStep << ", StepsPerOutput: " << this->StepsPerOutput
     << ", NumberOfOutputs: " << this->NumberOfOutputs << "\n";
}
