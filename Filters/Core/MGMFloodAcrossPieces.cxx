// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMFloodAcrossPieces.h"

#include <algorithm>

namespace mgm
{
namespace
{
/// (weight, particle) ordering of the flood's lists: lower weight first, then lower index.
bool Better(double w, std::int64_t p, double otherW, std::int64_t otherP)
{
  return w < otherW || (w == otherW && p < otherP);
}
} // namespace

std::size_t AddNeighbourRoots(const std::vector<SharedEntry>& received,
  const std::int64_t* ids,
  const double* weights,
  int K,
  std::vector<std::vector<FloodRoot>>& roots)
{
  std::size_t improved = 0;
  for (const SharedEntry& e : received)
  {
    const std::int64_t* list = ids + e.Vertex * K;
    const double* listWeights = weights + e.Vertex * K;
    bool better = true;
    int filled = 0;
    for (int k = 0; k < K && list[k] >= 0; ++k, ++filled)
    {
      if (list[k] == e.Particle)
      {
        better = e.Weight < listWeights[k];
        break;
      }
    }
    if (better && filled == K && std::find(list, list + K, e.Particle) == list + K)
    {
      better =
        Better(e.Weight, e.Particle, listWeights[K - 1], list[K - 1]); // beats the worst kept
    }
    if (!better)
    {
      continue;
    }
    std::vector<FloodRoot>& own = roots[e.Particle];
    auto root =
      std::find_if(own.begin(), own.end(), [&](const FloodRoot& r) { return r.Node == e.Vertex; });
    if (root == own.end())
    {
      own.push_back({ e.Vertex, e.Weight });
      ++improved;
    }
    else if (e.Weight < root->Weight)
    {
      root->Weight = e.Weight;
      ++improved;
    }
  }
  return improved;
}

std::vector<RootCandidate> NearestOfAll(const std::vector<RootCandidate>& candidates, int k)
{
  std::vector<RootCandidate> sorted;
  sorted.reserve(candidates.size());
  for (const RootCandidate& c : candidates)
  {
    if (c.GlobalId >= 0)
    {
      sorted.push_back(c);
    }
  }
  std::sort(sorted.begin(),
    sorted.end(),
    [](const RootCandidate& a, const RootCandidate& b)
    {
      if (a.Distance != b.Distance)
      {
        return a.Distance < b.Distance;
      }
      if (!std::equal(a.Position, a.Position + 3, b.Position))
      {
        return std::lexicographical_compare(a.Position, a.Position + 3, b.Position, b.Position + 3);
      }
      return a.GlobalId < b.GlobalId;
    });
  sorted.erase(
    std::unique(sorted.begin(),
      sorted.end(),
      [](const RootCandidate& a, const RootCandidate& b) { return a.GlobalId == b.GlobalId; }),
    sorted.end());
  if (sorted.size() > static_cast<std::size_t>(k))
  {
    sorted.resize(static_cast<std::size_t>(k));
  }
  return sorted;
}
std::vector<VolumeContact> BoundaryContacts(const VolumeCells& cells,
  int arcDimension,
  const std::vector<char>& shared)
{
  std::vector<VolumeContact> contacts;
  std::vector<std::vector<std::int64_t>> own; // the sub-cells of one volume
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    own.clear();
    for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
    {
      const std::int64_t* face = cells.FacePoints.data() + cells.FaceOffsets[f];
      const std::int64_t n = cells.FaceOffsets[f + 1] - cells.FaceOffsets[f];
      if (arcDimension == 2)
      {
        own.emplace_back(face, face + n);
      }
      for (std::int64_t i = 0; arcDimension < 2 && i < n; ++i)
      {
        if (arcDimension == 0)
        {
          own.push_back({ face[i] });
        }
        else
        {
          own.push_back({ face[i], face[(i + 1) % n] });
        }
      }
    }
    for (auto& points : own)
    {
      std::sort(points.begin(), points.end());
    }
    std::sort(own.begin(), own.end());
    own.erase(std::unique(own.begin(), own.end()), own.end());
    for (auto& points : own)
    {
      if (std::all_of(points.begin(), points.end(), [&](std::int64_t p) { return shared[p] != 0; }))
      {
        contacts.push_back({ static_cast<std::int64_t>(c), std::move(points) });
      }
    }
  }
  return contacts;
}
} // namespace mgm
