// SPDX-License-Identifier: GPL-3.0-or-later
// The topological flood over the pieces of a split mesh (vtkMGMPieces.h, FloodAcrossPieces):
// each piece floods, sends the lists of its border to the neighbouring pieces only, and
// floods again from what improves its own, until no list changes anywhere.
#include "vtkMGMPieces.h"

#include "MGMFloodAcrossPieces.h"
#include "MGMGeometry.h"

#include <vtkMultiProcessController.h>

#include <algorithm>
#include <iterator>
#include <map>
#include <memory>

namespace mgm
{
namespace vtk
{
namespace
{
/// Collective between neighbours: `mine[r]` sent to every process r that shares vertices
/// with this one (`neighbours[r]`), their data for this one received (empty elsewhere).
/// Blocking sends and receives in ascending order of the pair (lower process sends
/// first): the smallest pair not done yet can always proceed, so none waits forever.
std::vector<std::vector<double>> TradeWithNeighbours(vtkMultiProcessController* controller,
  const std::vector<char>& neighbours,
  const std::vector<std::vector<double>>& mine)
{
  Checkpoint(controller); // every process ready: none is left waiting on a send
  const int me = controller->GetLocalProcessId();
  const int sizeTag = 471101, dataTag = 471102;
  std::vector<std::vector<double>> theirs(neighbours.size());
  for (int r = 0; r < static_cast<int>(neighbours.size()); ++r)
  {
    if (!neighbours[r] || r == me)
    {
      continue;
    }
    auto send = [&]
    {
      vtkIdType length = static_cast<vtkIdType>(mine[r].size());
      controller->Send(&length, 1, r, sizeTag);
      if (length > 0)
      {
        controller->Send(mine[r].data(), length, r, dataTag);
      }
    };
    auto receive = [&]
    {
      vtkIdType length = 0;
      controller->Receive(&length, 1, r, sizeTag);
      theirs[r].resize(static_cast<std::size_t>(length));
      if (length > 0)
      {
        controller->Receive(theirs[r].data(), length, r, dataTag);
      }
      AddBytesReceived(
        static_cast<long long>(sizeof(vtkIdType) + sizeof(double) * theirs[r].size()));
    };
    if (me < r)
    {
      send();
      receive();
    }
    else
    {
      receive();
      send();
    }
  }
  return theirs;
}
} // namespace

namespace
{
/// The records a piece sends of its border volumes: [n, n global ids of the contact's
/// points, particle, weight, centroid xyz, arc value] per (contact, list entry), to the
/// processes that hold all the contact's points (only they can have a volume touching
/// it); and what it makes of the others' (a list entry of each local volume touching the
/// contact).
class VolumeTrade
{
public:
  VolumeTrade(const PieceVertices& vertices, const PieceVolumes& volumes, const FloodCosts& costs)
    : Volumes(volumes)
    , Costs(costs)
  {
    std::vector<char> shared(vertices.GlobalIds.size(), 0);
    for (std::int64_t v : vertices.Shared)
    {
      shared[v] = 1;
    }
    std::vector<std::vector<int>> holders(vertices.GlobalIds.size()); // per vertex, ascending
    for (std::size_t r = 0; r < vertices.SharedWith.size(); ++r)
    {
      for (std::int64_t v : vertices.SharedWith[r])
      {
        holders[v].push_back(static_cast<int>(r));
      }
    }
    for (VolumeContact& contact : BoundaryContacts(*volumes.Cells, volumes.ArcDimension, shared))
    {
      std::vector<std::int64_t> key;
      std::vector<int> ranks = holders[contact.Points.front()];
      for (std::int64_t point : contact.Points)
      {
        key.push_back(vertices.GlobalIds[point]);
        std::vector<int> both;
        std::set_intersection(ranks.begin(),
          ranks.end(),
          holders[point].begin(),
          holders[point].end(),
          std::back_inserter(both));
        ranks.swap(both);
      }
      std::sort(key.begin(), key.end());
      this->Touching[key].push_back(contact.Volume);
      this->Contacts.push_back({ contact.Volume, std::move(key), std::move(ranks) });
    }
  }

  /// The records for process `to` (-1: all of them, as this process sees its own).
  std::vector<double> Records(const std::int64_t* ids, const double* weights, int K, int to) const
  {
    std::vector<double> records;
    for (const auto& contact : this->Contacts)
    {
      if (to >= 0 && !std::binary_search(contact.Ranks.begin(), contact.Ranks.end(), to))
      {
        continue;
      }
      const std::int64_t v = contact.Volume;
      const double* c = &(*this->Volumes.Centroids)[3 * v];
      const double value = this->Volumes.ArcValues ? (*this->Volumes.ArcValues)[v] : 0.0;
      for (int i = 0; i < K && ids[v * K + i] >= 0; ++i)
      {
        records.push_back(static_cast<double>(contact.Key.size()));
        records.insert(records.end(), contact.Key.begin(), contact.Key.end());
        records.insert(records.end(),
          { static_cast<double>(ids[v * K + i]), weights[v * K + i], c[0], c[1], c[2], value });
      }
    }
    return records;
  }

  std::vector<SharedEntry> Entries(const std::vector<double>& records) const
  {
    std::vector<SharedEntry> entries;
    std::vector<std::int64_t> key;
    for (std::size_t r = 0; r < records.size();)
    {
      const auto n = static_cast<std::size_t>(records[r]);
      key.assign(records.begin() + r + 1, records.begin() + r + 1 + n);
      const double* rest = &records[r + 1 + n];
      r += 1 + n + 6;
      const auto touching = this->Touching.find(key);
      if (touching == this->Touching.end())
      {
        continue;
      }
      for (std::int64_t u : touching->second)
      {
        // the arc from the other piece's volume into u, as the graph of one piece weighs it
        const double* c = &(*this->Volumes.Centroids)[3 * u];
        const double arc = this->Volumes.ArcValues ? 0.5 * (rest[5] + (*this->Volumes.ArcValues)[u])
                           : this->Volumes.ArcLengths ? Distance(rest + 2, c)
                                                      : 1.0;
        const double node = this->Costs.Nodes.empty() ? 0.0 : this->Costs.Nodes[u];
        entries.push_back({ u, static_cast<std::int64_t>(rest[0]), rest[1] + (arc + node) });
      }
    }
    return entries;
  }

private:
  struct Contact
  {
    std::int64_t Volume;
    std::vector<std::int64_t> Key; ///< the global ids of its points, ascending
    std::vector<int> Ranks;        ///< the other processes that hold all of them, ascending
  };
  const PieceVolumes& Volumes;
  const FloodCosts& Costs;
  std::vector<Contact> Contacts;
  std::map<std::vector<std::int64_t>, std::vector<std::int64_t>> Touching; ///< key -> volumes
};
} // namespace

int FloodAcrossPieces(vtkMultiProcessController* controller,
  const PieceVertices& vertices,
  const PieceVolumes* volumes,
  const Graph& graph,
  const FloodCosts& costs,
  const FloodParameters& parameters,
  std::vector<std::vector<FloodRoot>>& roots,
  std::int64_t* ids,
  double* weights)
{
  const int K = parameters.MaximumNumberOfParticles;
  std::unique_ptr<VolumeTrade> trade(
    volumes ? new VolumeTrade(vertices, *volumes, costs) : nullptr);
  for (int floods = 1;; ++floods)
  {
    TopologicalFlood(graph, costs, roots, parameters, ids, weights);
    std::vector<SharedEntry> received;
    const auto processes = static_cast<std::size_t>(controller->GetNumberOfProcesses());
    std::vector<char> neighbours(processes, 0);
    for (std::size_t r = 0; r < processes && r < vertices.SharedWith.size(); ++r)
    {
      neighbours[r] = !vertices.SharedWith[r].empty();
    }
    if (trade)
    {
      // each neighbour's records of the contacts it shares with this one; this one's own
      // too, all taken in process order (as an all-gather would give them)
      std::vector<std::vector<double>> mine(processes);
      for (std::size_t r = 0; r < processes; ++r)
      {
        if (neighbours[r])
        {
          mine[r] = trade->Records(ids, weights, K, static_cast<int>(r));
        }
      }
      std::vector<std::vector<double>> lists = TradeWithNeighbours(controller, neighbours, mine);
      lists[controller->GetLocalProcessId()] = trade->Records(ids, weights, K, -1);
      for (const auto& list : lists)
      {
        const std::vector<SharedEntry> entries = trade->Entries(list);
        received.insert(received.end(), entries.begin(), entries.end());
      }
    }
    else
    {
      // (global id, particle, weight) of the lists of the vertices shared with each
      // neighbour, sent to it alone; the lists of every process holding a vertex, this
      // one's too, taken in process order (as an all-gather would give them)
      auto entries = [&](const std::vector<std::int64_t>& shared)
      {
        std::vector<double> list;
        for (std::int64_t v : shared)
        {
          for (int i = 0; i < K && ids[v * K + i] >= 0; ++i)
          {
            list.insert(list.end(),
              { static_cast<double>(vertices.GlobalIds[v]),
                static_cast<double>(ids[v * K + i]),
                weights[v * K + i] });
          }
        }
        return list;
      };
      std::vector<std::vector<double>> mine(processes);
      for (std::size_t r = 0; r < processes && r < vertices.SharedWith.size(); ++r)
      {
        mine[r] = entries(vertices.SharedWith[r]);
      }
      std::vector<std::vector<double>> lists = TradeWithNeighbours(controller, neighbours, mine);
      lists[controller->GetLocalProcessId()] = entries(vertices.Shared);
      for (const auto& list : lists)
      {
        for (std::size_t e = 0; e < list.size(); e += 3)
        {
          vertices.ForEachLocal(static_cast<std::int64_t>(list[e]),
            [&](std::int64_t v) {
              received.push_back({ v, static_cast<std::int64_t>(list[e + 1]), list[e + 2] });
            });
        }
      }
    }
    const vtkIdType improved =
      static_cast<vtkIdType>(AddNeighbourRoots(received, ids, weights, K, roots));
    if (SumOverPieces(controller, static_cast<std::size_t>(improved)) == 0)
    {
      return floods;
    }
  }
}
} // namespace vtk
} // namespace mgm
