// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMMassInteractionSource.h"

#include "MGMError.h"
#include "MGMMassInteraction.h"
#include "MGMValidation.h"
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
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <set>

vtkStandardNewMacro(vtkMGMMassInteractionSource);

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
constexpr double Pi = 3.14159265358979323846;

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
  bool operator()(double x[3])
  {
    if (!this->Mesh)
    {
      return true;
    }
    // a small tolerance keeps the points that lie on the mesh's boundary
    const vtkIdType cell =
      this->Locator->FindCell(x, this->Tolerance2, this->Cell, this->PCoords, this->Weights);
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
/// The network of the properties: a lattice or samples, inside the mesh or the bounds.
void BuildMasses(vtkDataSet* mesh,
  const double bounds[6],
  bool lattice,
  double h,
  int samples,
  int neighbours,
  int seed,
  const mgm::MassLink& prototype,
  double mass,
  mgm::MassNetwork& network)
{
  double box[6];
  std::copy(bounds, bounds + 6, box);
  if (mesh)
  {
    mesh->GetBounds(box);
  }
  Inside inside(mesh);
  std::set<std::pair<std::int64_t, std::int64_t>> pairs;
  // what the network will take, before any allocation: a lattice's index table and
  // masses and up to 13 links per mass; samples and their neighbours' links
  const double linkBytes = sizeof(mgm::MassLink) + 40.0; // the link and its pair in the set
  double cells = 1.0;
  for (int a = 0; a < 3 && lattice; ++a)
  {
    cells *= std::floor(std::max(0.0, box[2 * a + 1] - box[2 * a]) / h + 1e-9) + 1.0;
  }
  const std::string problem = lattice
    ? mgm::CheckMemory(cells * (8.0 + 32.0 + 13.0 * linkBytes),
        "a lattice of spacing " + mgm::Number(h) + " over the box of size " +
          mgm::Number(box[1] - box[0]) + " x " + mgm::Number(box[3] - box[2]) + " x " +
          mgm::Number(box[5] - box[4]) + " (" + mgm::Number(cells) + " lattice points)",
        "raise LatticeSpacing")
    : mgm::CheckMemory(static_cast<double>(samples) * (32.0 + neighbours * linkBytes),
        std::to_string(samples) + " sampled masses with " + std::to_string(neighbours) +
          " neighbours each",
        "lower NumberOfSamples");
  if (!problem.empty())
  {
    throw mgm::Error(problem);
  }
  if (lattice)
  {
    int n[3];
    for (int a = 0; a < 3; ++a)
    {
      n[a] =
        std::max(0, static_cast<int>(std::floor((box[2 * a + 1] - box[2 * a]) / h + 1e-9)) + 1);
    }
    std::vector<std::int64_t> index(static_cast<std::size_t>(n[0]) * n[1] * n[2], -1);
    auto cell = [&](int i, int j, int k)
    { return i + static_cast<std::size_t>(n[0]) * (j + static_cast<std::size_t>(n[1]) * k); };
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          double x[3] = { box[0] + i * h, box[2] + j * h, box[4] + k * h };
          if (inside(x))
          {
            index[cell(i, j, k)] = static_cast<std::int64_t>(network.Masses.size());
            network.Positions.insert(network.Positions.end(), x, x + 3);
            network.Masses.push_back(mass);
          }
        }
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const std::int64_t a = index[cell(i, j, k)];
          for (int dk = -1; dk <= 1 && a >= 0; ++dk)
            for (int dj = -1; dj <= 1; ++dj)
              for (int di = -1; di <= 1; ++di)
              {
                const int ii = i + di, jj = j + dj, kk = k + dk;
                if (ii < 0 || jj < 0 || kk < 0 || ii >= n[0] || jj >= n[1] || kk >= n[2])
                  continue;
                const std::int64_t b = index[cell(ii, jj, kk)];
                if (b > a)
                  pairs.emplace(a, b);
              }
        }
  }
  else
  {
    std::mt19937 rng(static_cast<unsigned>(seed));
    for (long attempt = 0; network.Masses.size() < static_cast<std::size_t>(samples); ++attempt)
    {
      if (attempt > 1000L * samples)
      {
        throw mgm::Error("could not place " + std::to_string(samples) +
                         " samples inside the mesh: is it volumetric and closed?");
      }
      double x[3];
      for (int a = 0; a < 3; ++a)
      {
        x[a] = std::uniform_real_distribution<double>(box[2 * a], box[2 * a + 1])(rng);
      }
      if (inside(x))
      {
        network.Positions.insert(network.Positions.end(), x, x + 3);
        network.Masses.push_back(mass);
      }
    }
    vtkNew<vtkDoubleArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(static_cast<vtkIdType>(network.Masses.size()));
    std::copy(network.Positions.begin(), network.Positions.end(), coordinates->GetPointer(0));
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(points);
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(cloud);
    locator->BuildLocator();
    vtkNew<vtkIdList> nearest;
    for (std::size_t a = 0; a < network.Masses.size(); ++a)
    {
      locator->FindClosestNPoints(neighbours + 1, &network.Positions[3 * a], nearest);
      for (vtkIdType i = 0; i < nearest->GetNumberOfIds(); ++i)
      {
        const std::int64_t b = nearest->GetId(i);
        if (b != static_cast<std::int64_t>(a))
          pairs.emplace(std::min<std::int64_t>(a, b), std::max<std::int64_t>(a, b));
      }
    }
  }
  for (const auto& p : pairs)
  {
    mgm::MassLink link = prototype;
    link.A = p.first;
    link.B = p.second;
    network.Links.push_back(link);
  }
}

/// The scenarios of the class description, on the network's bounding box.
void ApplyScenario(int scenario, double layer, double duration, mgm::MassNetwork& network)
{
  if (scenario == vtkMGMMassInteractionSource::CUSTOM || network.Size() == 0)
  {
    return;
  }
  double box[6] = { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  for (std::size_t i = 0; i < network.Size(); ++i)
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(box[2 * a], network.Positions[3 * i + a]);
      box[2 * a + 1] = std::max(box[2 * a + 1], network.Positions[3 * i + a]);
    }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (box[2 * a + 1] - box[2 * a] > box[2 * axis + 1] - box[2 * axis])
      axis = a;
  const double length = box[2 * axis + 1] - box[2 * axis];
  // a quarter spacing past the middle, so that no mass lies on the plane
  const double middle = 0.5 * (box[2 * axis] + box[2 * axis + 1]) + 0.5 * layer;
  network.DriveOfMass.assign(network.Size(), -1);
  network.Drives.assign(3, mgm::MassDrive());
  for (std::size_t i = 0; i < network.Size(); ++i)
  {
    const double x = network.Positions[3 * i + axis];
    if (x <= box[2 * axis] + layer)
      network.DriveOfMass[i] = scenario == vtkMGMMassInteractionSource::DROP         ? -1
                               : scenario == vtkMGMMassInteractionSource::PULL_APART ? 1
                                                                                     : 0;
    else if (x >= box[2 * axis + 1] - layer && scenario != vtkMGMMassInteractionSource::DROP)
      network.DriveOfMass[i] = 2;
  }
  switch (scenario)
  {
    case vtkMGMMassInteractionSource::PULL_APART:
      network.Drives[1].Velocity[axis] = -0.15 * length / duration;
      network.Drives[2].Velocity[axis] = 0.15 * length / duration;
      for (mgm::MassLink& l : network.Links)
      {
        const bool across = (network.Positions[3 * l.A + axis] - middle) *
                              (network.Positions[3 * l.B + axis] - middle) <
                            0;
        l.BreakingElongation = across ? 0.05 : 0.0;
      }
      break;
    case vtkMGMMassInteractionSource::DROP:
      network.Gravity[0] = network.Gravity[1] = 0.0;
      network.Gravity[2] = -9.81;
      network.Floor = true;
      network.FloorHeight = box[4] - 0.25 * std::max(box[5] - box[4], 0.1 * length);
      break;
    case vtkMGMMassInteractionSource::TWIST:
    {
      mgm::MassDrive& turn = network.Drives[2];
      turn.AngularVelocity = 0.5 * Pi / duration;
      std::fill(turn.Axis, turn.Axis + 3, 0.0);
      turn.Axis[axis] = 1.0;
      for (int a = 0; a < 3; ++a)
        turn.Center[a] = 0.5 * (box[2 * a] + box[2 * a + 1]);
      break;
    }
    case vtkMGMMassInteractionSource::PLASTIC_BEND:
    {
      // the far end turns 45 degrees about the fixed end's centre over the first half,
      // then is let go: the yielded links keep most of the bend
      const int across = axis == 2 ? 0 : 2; // the bend lies in the plane (axis, across)
      mgm::MassDrive& bend = network.Drives[2];
      bend.Until = 0.5 * duration;
      bend.AngularVelocity = 0.25 * Pi / bend.Until;
      std::fill(bend.Axis, bend.Axis + 3, 0.0);
      bend.Axis[3 - axis - across] = axis == 0 ? 1.0 : -1.0;
      for (int a = 0; a < 3; ++a)
        bend.Center[a] = 0.5 * (box[2 * a] + box[2 * a + 1]);
      bend.Center[axis] = box[2 * axis];
      for (mgm::MassLink& l : network.Links)
        l.PlasticYield = 0.02;
      network.Drag = std::max(network.Drag, 5.0 * network.Masses[0]); // settles once let go
      break;
    }
  }
}
} // namespace

int vtkMGMMassInteractionSource::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataSet* mesh = vtkDataSet::GetData(inputVector[0], 0);
  Cache& cache = *this->Simulation;
  const vtkMTimeType meshTime = mesh ? mesh->GetMTime() : 0;
  if (!cache.Valid || cache.BuildTime < this->GetMTime() || cache.Mesh != mesh ||
      cache.MeshTime != meshTime)
  {
    cache.Valid = false;
    try
    {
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
        { "TimeStep", this->TimeStep } });
      if (!problem.empty())
      {
        throw mgm::Error(problem);
      }
      mgm::MassNetwork network;
      if (this->NetworkFileName && *this->NetworkFileName)
      {
        std::ifstream file(this->NetworkFileName);
        if (!file || vtksys::SystemTools::FileIsDirectory(this->NetworkFileName))
        {
          throw mgm::Error(std::string("cannot open the network file '") + this->NetworkFileName +
                           (file ? "' (it is a directory)" : "'") +
                           "; check the path: it names a text file of mass and link lines.");
        }
        network = mgm::ReadMassNetwork(file, this->NetworkFileName);
      }
      else
      {
        mgm::MassLink prototype;
        prototype.Stiffness = this->Stiffness;
        prototype.Damping = this->Damping;
        prototype.BreakingElongation = this->BreakingElongation;
        prototype.PlasticYield = this->PlasticYield;
        BuildMasses(mesh,
          this->Bounds,
          this->Network == LATTICE,
          this->LatticeSpacing,
          this->NumberOfSamples,
          this->NumberOfNeighbors,
          this->Seed,
          prototype,
          this->Mass,
          network);
        std::copy(this->Gravity, this->Gravity + 3, network.Gravity);
        network.Drag = this->Drag;
        network.Floor = this->Floor;
        network.FloorHeight = this->FloorHeight;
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
      const double duration =
        std::max(1e-12, static_cast<double>(this->NumberOfOutputs - 1) * this->StepsPerOutput * this->TimeStep);
      ApplyScenario(this->Scenario, 0.5 * this->LatticeSpacing, duration, network);
      if (network.Size() > 0)
      {
        this->StableTimeStep = mgm::StabilityBound(network);
      }
      cache.Motion = mgm::Simulate(network, parameters);
      cache.Network = std::move(network);
    }
    catch (const mgm::Error& e)
    {
      vtkErrorMacro("MGM Mass Interaction: " << e.what());
      return 0;
    }
    cache.Valid = true;
    cache.BuildTime = this->GetMTime();
    cache.Mesh = mesh;
    cache.MeshTime = meshTime;
  }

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
  return 1;
}

void vtkMGMMassInteractionSource::PrintSelf(ostream& os, vtkIndent indent)
{
  static const char* scenarios[] = { "Custom", "PullApart", "Drop", "Twist", "PlasticBend" };
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scenario: " << scenarios[this->Scenario] << "\n";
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
  os << indent << "TimeStep: " << this->TimeStep << ", StepsPerOutput: " << this->StepsPerOutput
     << ", NumberOfOutputs: " << this->NumberOfOutputs << "\n";
}
