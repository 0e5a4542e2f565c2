// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMPieces.h"

#include "MGMFilter.h" // NodeParticleSet
#include "MGMFloodAcrossPieces.h"
#include "MGMGeometry.h"
#include "vtkMGMPipelineHelpers.h"

#include <vtkAlgorithm.h>
#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkGenerateGlobalIds.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <memory>

namespace mgm
{
namespace vtk
{
namespace
{
long long Received = 0; ///< bytes this process received from the others (BytesReceived)

/// What a process brings to a collective step.
enum Status : vtkIdType
{
  Ready = 0,
  Failed = 1,
  Stopped = 2, ///< the user aborted it
};

/// A step's name as a number every process computes alike (FNV-1a, 62 bits).
vtkIdType SiteNumber(const char* site)
{
  std::uint64_t hash = 14695981039346656037ull;
  for (const char* c = site ? site : ""; *c; ++c)
  {
    hash = (hash ^ static_cast<unsigned char>(*c)) * 1099511628211ull;
  }
  return static_cast<vtkIdType>(hash >> 2);
}

/// Collective, unchecked: every process's `mine`, concatenated in process order.
template<typename T>
std::vector<T> RawAllGatherV(vtkMultiProcessController* controller,
  const std::vector<T>& mine,
  const std::vector<vtkIdType>& lengths)
{
  const auto processes = lengths.size();
  std::vector<vtkIdType> counts(lengths), offsets(processes, 0);
  for (std::size_t p = 1; p < processes; ++p)
  {
    offsets[p] = offsets[p - 1] + lengths[p - 1];
  }
  std::vector<T> all(static_cast<std::size_t>(offsets.back() + lengths.back()));
  if (!all.empty()) // every process knows the total, so every one skips it or none does
  {
    const T none{}; // a valid address for a process that sends nothing
    controller->AllGatherV(mine.empty() ? &none : mine.data(),
      all.data(),
      static_cast<vtkIdType>(mine.size()),
      counts.data(),
      offsets.data());
  }
  return all;
}

/// Every process has reached a collective step: the message all of them agree on, from
/// each one's status, step and message (`texts`, in process order).
PiecesFailure AgreedFailure(const std::vector<vtkIdType>& statuses,
  const std::vector<std::string>& texts)
{
  const auto processes = statuses.size();
  const auto of = " of " + std::to_string(processes);
  for (std::size_t p = 0; p < processes; ++p)
  {
    if (statuses[p] == Failed)
    {
      const auto others = std::count(statuses.begin(), statuses.end(), Failed) - 1;
      return PiecesFailure(
        "process " + std::to_string(p) + of + ": " + texts[p] +
          (others > 0 ? " (" + std::to_string(others) + " other process(es) failed too)" : ""),
        false);
    }
  }
  for (std::size_t p = 0; p < processes; ++p)
  {
    if (statuses[p] == Stopped)
    {
      return PiecesFailure("aborted on process " + std::to_string(p) + of + ".", true);
    }
  }
  std::string steps;
  for (std::size_t p = 0; p < processes; ++p)
  {
    steps += (p ? ", process " : "process ") + std::to_string(p) + " at " + texts[p];
  }
  return PiecesFailure("the processes reached different collective steps (" + steps +
                         "): every process must run the same pipeline with the same settings "
                         "and the same particles.",
    false);
}

/**
 * Collective: every process's `value`, in process order, when every process is ready at
 * the same step `site`; else every process throws the same PiecesFailure (its message
 * names the process that failed and why, from `message`).
 */
std::vector<vtkIdType> GatherChecked(vtkMultiProcessController* controller,
  vtkIdType value,
  Status status,
  const char* site,
  const std::string& message = std::string())
{
  const int processes = controller->GetNumberOfProcesses();
  const vtkIdType mine[3] = { value, status, SiteNumber(site) };
  std::vector<vtkIdType> all(3 * static_cast<std::size_t>(processes));
  controller->AllGather(mine, all.data(), 3);
  Received += static_cast<long long>(3 * sizeof(vtkIdType)) * (processes - 1);
  bool agreed = true;
  std::vector<vtkIdType> values(processes), statuses(processes);
  for (int p = 0; p < processes; ++p)
  {
    values[p] = all[3 * p];
    statuses[p] = all[3 * p + 1];
    agreed = agreed && statuses[p] == Ready && all[3 * p + 2] == all[2];
  }
  if (agreed)
  {
    return values;
  }
  // every process is at this step: they trade what they know (their message, or their
  // step), then every one stops with the same failure
  const std::string text =
    status == Failed ? message.substr(0, 2000) : std::string("'") + (site ? site : "") + "'";
  const std::vector<char> mineText(text.begin(), text.end());
  std::vector<vtkIdType> lengths(processes);
  const vtkIdType length = static_cast<vtkIdType>(mineText.size());
  controller->AllGather(&length, lengths.data(), 1);
  const std::vector<char> letters = RawAllGatherV(controller, mineText, lengths);
  std::vector<std::string> texts(processes);
  std::size_t at = 0;
  for (int p = 0; p < processes; ++p)
  {
    texts[p].assign(letters.begin() + at, letters.begin() + at + lengths[p]);
    at += static_cast<std::size_t>(lengths[p]);
  }
  throw AgreedFailure(statuses, texts);
}

/// Collective: every process's `mine`, concatenated in process order (checked first).
template<typename T>
std::vector<T> AllGatherV(vtkMultiProcessController* controller,
  const std::vector<T>& mine,
  std::vector<vtkIdType>* lengthsOut = nullptr,
  const char* site = __builtin_FUNCTION())
{
  const std::vector<vtkIdType> lengths =
    GatherChecked(controller, static_cast<vtkIdType>(mine.size()), Ready, site);
  std::vector<T> all = RawAllGatherV(controller, mine, lengths);
  Received += static_cast<long long>(sizeof(T)) *
              (static_cast<long long>(all.size()) - static_cast<long long>(mine.size()));
  if (lengthsOut)
  {
    *lengthsOut = lengths;
  }
  return all;
}

/// Collective: the sum (or the maximum) of `mine` over the processes, element-wise.
std::vector<vtkIdType> AllReduce(vtkMultiProcessController* controller,
  const std::vector<vtkIdType>& mine,
  int operation,
  const char* site)
{
  Checkpoint(controller, site);
  std::vector<vtkIdType> all(mine.size());
  if (!mine.empty())
  {
    controller->AllReduce(mine.data(), all.data(), static_cast<vtkIdType>(mine.size()), operation);
    Received += static_cast<long long>(sizeof(vtkIdType) * mine.size()) *
                (controller->GetNumberOfProcesses() - 1);
  }
  return all;
}
} // namespace

void Checkpoint(vtkMultiProcessController* controller, const char* site)
{
  if (controller)
  {
    GatherChecked(controller, 0, Ready, site);
  }
}

void FailTogether(vtkMultiProcessController* controller, const std::string& message, bool aborted)
{
  GatherChecked(controller, 0, aborted ? Stopped : Failed, "a failure", message);
  throw PiecesFailure(message, aborted); // not reached: GatherChecked throws
}

void AddBytesReceived(long long bytes)
{
  Received += bytes;
}

long long BytesReceived()
{
  return Received;
}

bool RequestsPieces(vtkInformation* outputInformation)
{
  return outputInformation &&
         outputInformation->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) &&
         outputInformation->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
}

vtkMultiProcessController* PiecesController(vtkInformation* outputInformation)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return RequestsPieces(outputInformation) && controller && controller->GetNumberOfProcesses() > 1
           ? controller
           : nullptr;
}

void AgreeOnProblem(vtkMultiProcessController* controller,
  const std::string& problem,
  const char* site)
{
  if (problem.empty())
  {
    Checkpoint(controller, site);
    return;
  }
  FailTogether(controller, problem, false);
}

void AgreeOnParticles(vtkMultiProcessController* controller, vtkPointSet* particles)
{
  // a digest of the coordinates as stored (FNV-1a over their bytes, 62 bits)
  vtkDataArray* coordinates =
    particles && particles->GetPoints() ? particles->GetPoints()->GetData() : nullptr;
  const vtkIdType n = coordinates ? coordinates->GetNumberOfTuples() : 0;
  std::uint64_t digest = 14695981039346656037ull;
  if (n > 0)
  {
    const auto* bytes = static_cast<const unsigned char*>(coordinates->GetVoidPointer(0));
    const auto size = static_cast<std::size_t>(n) * 3 * coordinates->GetDataTypeSize();
    for (std::size_t b = 0; b < size; ++b)
    {
      digest = (digest ^ bytes[b]) * 1099511628211ull;
    }
  }
  // a particle that is not finite is this process's own error, named
  Particles copy;
  AgreeOnProblem(controller,
    particles ? ExtractParticles(particles, "particles", copy) : std::string(),
    "AgreeOnParticles");
  const std::vector<vtkIdType> counts = GatherChecked(controller, n, Ready, "AgreeOnParticles");
  const std::vector<vtkIdType> digests =
    GatherChecked(controller, static_cast<vtkIdType>(digest >> 2), Ready, "AgreeOnParticles");
  for (std::size_t r = 1; r < counts.size(); ++r)
  {
    if (counts[r] != counts[0] || digests[r] != digests[0])
    {
      const std::string of = " of " + std::to_string(counts.size());
      throw PiecesFailure(
        "process " + std::to_string(r) + of + " holds " +
          (counts[r] == counts[0]
              ? "its particles at other positions than process 0"
              : std::to_string(counts[r]) + " particles, process 0 " + std::to_string(counts[0])) +
          ": every process must read the same motion at the same time.",
        false);
    }
  }
}

long long SumOverPieces(vtkMultiProcessController* controller, std::size_t count, const char* site)
{
  return AllReduce(controller, { static_cast<vtkIdType>(count) }, vtkCommunicator::SUM_OP, site)[0];
}

namespace
{
template<typename T, typename Wire>
void BroadcastVector(vtkMultiProcessController* controller, std::vector<T>& data, const char* site)
{
  static_assert(sizeof(T) == sizeof(Wire), "sent as it is");
  Checkpoint(controller, site);
  vtkIdType length = static_cast<vtkIdType>(data.size());
  controller->Broadcast(&length, 1, 0);
  data.resize(static_cast<std::size_t>(length));
  if (length > 0)
  {
    controller->Broadcast(reinterpret_cast<Wire*>(data.data()), length, 0);
  }
  if (controller->GetLocalProcessId() != 0)
  {
    Received += static_cast<long long>(sizeof(vtkIdType) + sizeof(T) * data.size());
  }
}
} // namespace

void BroadcastFromFirst(vtkMultiProcessController* controller,
  std::vector<double>& data,
  const char* site)
{
  BroadcastVector<double, double>(controller, data, site);
}

void BroadcastFromFirst(vtkMultiProcessController* controller,
  std::vector<std::int64_t>& data,
  const char* site)
{
  BroadcastVector<std::int64_t, vtkTypeInt64>(controller, data, site);
}

void BroadcastFromFirst(vtkMultiProcessController* controller,
  std::vector<char>& data,
  const char* site)
{
  BroadcastVector<char, char>(controller, data, site);
}

void BroadcastFromFirst(vtkMultiProcessController* controller, std::string& text, const char* site)
{
  std::vector<char> letters(text.begin(), text.end());
  BroadcastFromFirst(controller, letters, site);
  text.assign(letters.begin(), letters.end());
}

std::string OnFirstForAll(vtkMultiProcessController* controller,
  const std::function<std::string(bool& aborted)>& work,
  const std::function<void()>& share,
  bool& aborted)
{
  aborted = false;
  std::string problem;
  if (!controller || controller->GetLocalProcessId() == 0)
  {
    try
    {
      problem = work(aborted);
    }
    catch (const std::bad_alloc&)
    {
      problem = "out of memory; lower the sizes asked for (or raise MGM_MEMORY_LIMIT_MIB only "
                "if the machine has the memory).";
    }
    catch (const std::exception& e)
    {
      problem = std::string("unexpected failure: ") + e.what();
    }
  }
  if (controller)
  {
    BroadcastFromFirst(controller, problem);
    if (problem.empty())
    {
      share();
    }
  }
  return problem;
}

namespace
{
void EmptyOutputs(vtkInformationVector* outputVector)
{
  for (int port = 0; outputVector && port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* data =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      data->Initialize();
    }
  }
}
} // namespace

int EndSourceStep(vtkAlgorithm* source,
  const char* name,
  const std::exception& error,
  vtkInformationVector* outputVector)
{
  if (dynamic_cast<const std::bad_alloc*>(&error))
  {
    vtkErrorWithObjectMacro(source,
      << name
      << ": out of memory; lower the sizes asked for (or raise MGM_MEMORY_LIMIT_MIB only if "
         "the machine has the memory).");
  }
  else
  {
    vtkErrorWithObjectMacro(source, << name << ": unexpected failure: " << error.what());
  }
  EmptyOutputs(outputVector);
  return 0;
}

int EndSourceStep(vtkAlgorithm* source,
  const PiecesFailure& failure,
  vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetLocalProcessId() == 0)
  {
    vtkErrorWithObjectMacro(source, << failure.what());
  }
  EmptyOutputs(outputVector);
  return 0;
}

vtkSmartPointer<vtkUnstructuredGrid> GatherOnFirst(vtkMultiProcessController* controller,
  vtkDataSet* piece)
{
  Checkpoint(controller, "GatherOnFirst");
  vtkNew<vtkUnstructuredGrid> empty;
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->Gather(piece ? static_cast<vtkDataObject*>(piece) : empty.Get(), pieces, 0);
  if (controller->GetLocalProcessId() != 0)
  {
    return nullptr;
  }
  vtkNew<vtkAppendFilter> append;
  for (const auto& p : pieces)
  {
    if (vtkDataSet* data = vtkDataSet::SafeDownCast(p))
    {
      Received += data->GetActualMemorySize() * 1024LL;
      append->AddInputData(data);
    }
  }
  append->Update();
  return append->GetOutput();
}

std::vector<double> AllGatherDoubles(vtkMultiProcessController* controller,
  const std::vector<double>& mine,
  const char* site)
{
  return AllGatherV(controller, mine, nullptr, site);
}

std::vector<std::int64_t> AllGatherIds(vtkMultiProcessController* controller,
  const std::vector<std::int64_t>& mine,
  const char* site)
{
  static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "ids sent as they are");
  const std::vector<vtkIdType> all =
    AllGatherV(controller, std::vector<vtkIdType>(mine.begin(), mine.end()), nullptr, site);
  return { all.begin(), all.end() };
}

vtkUnstructuredGrid* WithGlobalIds(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* mesh,
  NumberedMesh& numbered,
  bool& generated)
{
  const bool lacks = mesh && mesh->GetNumberOfPoints() > 0 && !mesh->GetPointData()->GetGlobalIds();
  generated = SumOverPieces(controller, lacks ? 1 : 0) > 0;
  if (!generated)
  {
    numbered = NumberedMesh();
    return mesh;
  }
  const bool kept =
    numbered.Mesh && numbered.From == mesh && mesh && numbered.Time == mesh->GetMTime();
  if (SumOverPieces(controller, kept ? 0 : 1) > 0)
  {
    // the numbering joins the pieces by their points' positions (ParaView's exchange, which
    // waits forever on a NaN): every piece's points are finite first, or every process stops
    std::vector<double> xyz;
    AgreeOnProblem(controller, mesh ? ExtractPoints(mesh, xyz) : std::string());
    vtkNew<vtkUnstructuredGrid> copy;
    if (mesh)
    {
      copy->ShallowCopy(mesh);
    }
    vtkNew<vtkGenerateGlobalIds> generate;
    generate->SetController(controller);
    generate->SetInputData(copy);
    generate->Update();
    numbered.Mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
    numbered.Mesh->ShallowCopy(generate->GetOutputDataObject(0));
    numbered.From = mesh;
    numbered.Time = mesh ? mesh->GetMTime() : 0;
  }
  return numbered.Mesh;
}

std::string ReadGlobalIds(vtkUnstructuredGrid* mesh, PieceVertices& vertices)
{
  vertices = PieceVertices();
  const vtkIdType n = mesh ? mesh->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    return std::string();
  }
  vtkDataArray* given = mesh->GetPointData()->GetGlobalIds();
  if (!given)
  {
    return "the mesh is split into pieces over processes but has no global point ids (point "
           "data GlobalIds): the topological flood needs them to join the pieces; apply "
           "Generate Global Ids (vtkGenerateGlobalIds) after the distribution (e.g. "
           "RedistributeDataSet), or use the geometric metric, which needs none.";
  }
  vtkNew<vtkIdTypeArray> ids;
  ids->DeepCopy(given);
  if (ids->GetNumberOfTuples() != n || ids->GetNumberOfComponents() != 1)
  {
    return "the global point ids ('" + std::string(given->GetName() ? given->GetName() : "") +
           "') have " + std::to_string(ids->GetNumberOfTuples()) + " tuples of " +
           std::to_string(ids->GetNumberOfComponents()) + " components for " + std::to_string(n) +
           " points: one id per point is needed.";
  }
  vertices.GlobalIds.assign(ids->GetPointer(0), ids->GetPointer(0) + n);
  vertices.Local.reserve(static_cast<std::size_t>(n));
  for (vtkIdType v = 0; v < n; ++v)
  {
    const std::int64_t id = vertices.GlobalIds[v];
    const auto first = vertices.Local.emplace(id, v);
    if (first.second)
    {
      continue;
    }
    double a[3], b[3];
    mesh->GetPoint(first.first->second, a);
    mesh->GetPoint(v, b);
    if (!std::equal(a, a + 3, b))
    {
      return "the global point id " + std::to_string(id) +
             " is given to two points of one piece (" + std::to_string(first.first->second) +
             " and " + std::to_string(v) +
             ") at different positions: regenerate them (Generate Global Ids merges coincident "
             "points).";
    }
    auto& copies = vertices.Copies[id];
    if (copies.empty())
    {
      copies.push_back(first.first->second);
    }
    copies.push_back(v);
  }
  return std::string();
}

std::string ReadVolumeGlobalIds(vtkUnstructuredGrid* mesh,
  const std::vector<std::int64_t>& cellIds,
  PieceVertices& vertices)
{
  vertices.VolumeGlobalIds.clear();
  vertices.LocalVolume.clear();
  vtkDataArray* given = mesh ? mesh->GetCellData()->GetGlobalIds() : nullptr;
  if (!given)
  {
    return std::string();
  }
  vtkNew<vtkIdTypeArray> ids;
  ids->DeepCopy(given);
  if (ids->GetNumberOfTuples() != mesh->GetNumberOfCells() || ids->GetNumberOfComponents() != 1)
  {
    return "the global cell ids have " + std::to_string(ids->GetNumberOfTuples()) + " tuples for " +
           std::to_string(mesh->GetNumberOfCells()) + " cells: one id per cell is needed.";
  }
  for (std::size_t v = 0; v < cellIds.size(); ++v)
  {
    vertices.VolumeGlobalIds.push_back(ids->GetValue(cellIds[v]));
    vertices.LocalVolume.emplace(vertices.VolumeGlobalIds.back(), static_cast<std::int64_t>(v));
  }
  return std::string();
}

void FindSharedVertices(vtkMultiProcessController* controller, PieceVertices& vertices)
{
  const std::vector<vtkIdType> mine(vertices.GlobalIds.begin(), vertices.GlobalIds.end());
  std::vector<vtkIdType> lengths;
  const std::vector<vtkIdType> all = AllGatherV(controller, mine, &lengths);
  // the other processes holding each of this piece's vertices
  const int me = controller->GetLocalProcessId();
  std::unordered_map<std::int64_t, std::vector<int>> holders;
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(vertices.GlobalIds.size()); ++v)
  {
    holders[vertices.GlobalIds[v]];
  }
  std::size_t at = 0;
  for (int r = 0; r < static_cast<int>(lengths.size()); ++r)
  {
    for (vtkIdType k = 0; k < lengths[r]; ++k, ++at)
    {
      const auto found = holders.find(all[at]);
      if (r != me && found != holders.end())
      {
        found->second.push_back(r);
      }
    }
  }
  vertices.Shared.clear();
  vertices.SharedWith.assign(lengths.size(), {});
  for (std::size_t v = 0; v < vertices.GlobalIds.size(); ++v)
  {
    const auto& others = holders[vertices.GlobalIds[v]];
    if (!others.empty() || vertices.Copies.count(vertices.GlobalIds[v]))
    {
      vertices.Shared.push_back(static_cast<std::int64_t>(v));
    }
    for (int r : others)
    {
      vertices.SharedWith[r].push_back(static_cast<std::int64_t>(v));
    }
  }
}

std::vector<int> FirstVolumeOwners(vtkMultiProcessController* controller,
  const std::vector<double>& keys)
{
  const std::size_t P = keys.size() / 3;
  const std::vector<double> all = AllGatherV(controller, keys);
  std::vector<int> owners(P, -1);
  for (std::size_t p = 0; p < P; ++p)
  {
    const double* best = nullptr;
    for (std::size_t offset = 0; offset < all.size(); offset += 3 * P)
    {
      const double* key = &all[offset + 3 * p];
      if (std::isfinite(key[0]) &&
          (!best || std::lexicographical_compare(key, key + 3, best, best + 3)))
      {
        best = key;
      }
    }
    // pieces share no volume: a key equal to the best is this piece's own volume
    owners[p] = !best ? -1 : std::equal(best, best + 3, &keys[3 * p]) ? 1 : 0;
  }
  return owners;
}

void UniteSharedLists(vtkMultiProcessController* controller,
  const PieceVertices& vertices,
  std::vector<std::vector<std::int64_t>>& lists)
{
  std::vector<vtkIdType> mine; // (global id, particle) of the shared vertices' lists
  for (std::int64_t v : vertices.Shared)
  {
    for (std::int64_t p : lists[v])
    {
      mine.insert(
        mine.end(), { static_cast<vtkIdType>(vertices.GlobalIds[v]), static_cast<vtkIdType>(p) });
    }
  }
  const std::vector<vtkIdType> all = AllGatherV(controller, mine);
  for (std::size_t e = 0; e < all.size(); e += 2)
  {
    vertices.ForEachLocal(all[e], [&](std::int64_t v) { lists[v].push_back(all[e + 1]); });
  }
  for (std::int64_t v : vertices.Shared)
  {
    std::sort(lists[v].begin(), lists[v].end());
    lists[v].erase(std::unique(lists[v].begin(), lists[v].end()), lists[v].end());
  }
}

std::int64_t LabelClustersOfAllPieces(vtkMultiProcessController* controller,
  const std::int64_t* ids,
  std::size_t numberOfNodes,
  int width,
  std::int64_t* clusters)
{
  // this piece's distinct sets, sent as [size, particle indices...]
  std::map<std::vector<std::int64_t>, std::int64_t> sets;
  std::vector<std::int64_t> key;
  for (std::size_t node = 0; node < numberOfNodes; ++node)
  {
    NodeParticleSet(ids, node, width, key);
    sets.emplace(key, 0);
  }
  std::vector<vtkIdType> mine;
  for (const auto& set : sets)
  {
    mine.push_back(static_cast<vtkIdType>(set.first.size()));
    mine.insert(mine.end(), set.first.begin(), set.first.end());
  }
  const std::vector<vtkIdType> all = AllGatherV(controller, mine);
  std::map<std::vector<std::int64_t>, std::int64_t> everyone; // ordered: the ids' order
  for (std::size_t r = 0; r < all.size(); r += 1 + static_cast<std::size_t>(all[r]))
  {
    everyone.emplace(
      std::vector<std::int64_t>(all.begin() + r + 1, all.begin() + r + 1 + all[r]), 0);
  }
  std::int64_t label = 0;
  for (auto& set : everyone)
  {
    set.second = label++;
  }
  for (std::size_t node = 0; node < numberOfNodes; ++node)
  {
    NodeParticleSet(ids, node, width, key);
    clusters[node] = everyone[key];
  }
  return label;
}

void GlobalRoots(vtkMultiProcessController* controller,
  const std::vector<std::int64_t>& nodeGlobalIds,
  const std::unordered_map<std::int64_t, std::int64_t>& localNodes,
  const std::vector<double>& positions,
  const std::vector<double>& particles,
  bool enclosing,
  int k,
  bool hybrid,
  const std::vector<double>& enclosingKeys,
  std::vector<std::vector<FloodRoot>>& roots,
  std::vector<std::int64_t>& outside)
{
  const std::size_t P = particles.size() / 3;
  roots.resize(P);
  std::vector<char> local(P, 0); // 1: the particle's roots are this piece's own
  if (enclosing)
  {
    // every piece's volume for each particle: the first centroid wins
    const std::vector<int> owners = FirstVolumeOwners(controller, enclosingKeys);
    outside.clear();
    for (std::size_t p = 0; p < P; ++p)
    {
      local[p] = owners[p] >= 0;
      if (owners[p] == 0)
      {
        roots[p].clear(); // in another piece's volume
      }
      if (owners[p] < 0)
      {
        outside.push_back(static_cast<std::int64_t>(p));
      }
    }
    k = 1; // the fallback: the nearest vertex
  }
  // the k nearest vertices of all pieces for the others: each piece's candidates, padded
  // (distance, position, global id) per candidate
  std::vector<double> mine(5 * P * k, -1.0);
  for (std::size_t p = 0; p < P; ++p)
  {
    for (std::size_t i = 0; !local[p] && i < roots[p].size() && i < static_cast<std::size_t>(k);
         ++i)
    {
      double* c = &mine[5 * (p * k + i)];
      const double* y = &positions[3 * roots[p][i].Node];
      c[0] = Distance(&particles[3 * p], y);
      std::copy(y, y + 3, c + 1);
      c[4] = static_cast<double>(nodeGlobalIds[roots[p][i].Node]);
    }
  }
  const std::vector<double> all = AllGatherV(controller, mine);
  const std::size_t stride = 5 * P * k;
  for (std::size_t p = 0; p < P; ++p)
  {
    if (local[p])
    {
      continue;
    }
    std::vector<RootCandidate> candidates;
    for (std::size_t offset = 0; offset < all.size(); offset += stride)
    {
      for (int i = 0; i < k; ++i)
      {
        const double* c = &all[offset + 5 * (p * k + i)];
        candidates.push_back({ c[4] < 0 ? std::numeric_limits<double>::infinity() : c[0],
          { c[1], c[2], c[3] },
          static_cast<std::int64_t>(c[4]) });
      }
    }
    roots[p].clear();
    for (const RootCandidate& c : NearestOfAll(candidates, k))
    {
      const auto here = localNodes.find(c.GlobalId);
      if (here != localNodes.end())
      {
        roots[p].push_back({ here->second, hybrid ? c.Distance : 0.0 });
      }
    }
  }
}

} // namespace vtk
} // namespace mgm
