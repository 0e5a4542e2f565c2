// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMUnsew.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace mgm
{
namespace
{
std::int64_t Find(std::vector<std::int64_t>& parent, std::int64_t a)
{
  while (parent[a] != a)
  {
    a = parent[a] = parent[parent[a]];
  }
  return a;
}
} // namespace

UnsewResult UnsewFaces(const VolumeCells& cells,
  const std::vector<std::array<std::int64_t, 3>>& cutFaces)
{
  std::vector<std::array<std::int64_t, 3>> cut(cutFaces);
  std::sort(cut.begin(), cut.end());
  const auto isCut = [&](const std::array<std::int64_t, 3>& key)
  { return std::binary_search(cut.begin(), cut.end(), key); };
  const std::size_t n = cells.NumberOfPoints, numberOfCells = cells.NumberOfCells();
  // the vertices of the cut faces, and every point's cells
  std::vector<char> onCut(n, 0);
  std::vector<std::vector<std::int64_t>> star(n);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (std::int64_t id : cells.CellPoints(c))
    {
      star[id].push_back(static_cast<std::int64_t>(c));
    }
    for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
    {
      if (isCut(FaceKey(cells, f)))
      {
        for (std::int64_t i = cells.FaceOffsets[f]; i < cells.FaceOffsets[f + 1]; ++i)
        {
          onCut[cells.FacePoints[i]] = 1;
        }
      }
    }
  }

  UnsewResult result;
  result.Cells = cells;
  result.SourcePoint.resize(n);
  std::iota(result.SourcePoint.begin(), result.SourcePoint.end(), 0);
  std::vector<std::int64_t> parent;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (!onCut[v])
    {
      continue;
    }
    // group the cells around v through the faces at v that are not cut
    const std::vector<std::int64_t>& around = star[v];
    parent.resize(around.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::map<std::array<std::int64_t, 3>, std::int64_t> firstWithFace;
    for (std::size_t s = 0; s < around.size(); ++s)
    {
      const std::int64_t c = around[s];
      for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
      {
        const auto begin = cells.FacePoints.begin() + cells.FaceOffsets[f];
        const auto end = cells.FacePoints.begin() + cells.FaceOffsets[f + 1];
        const auto key = FaceKey(cells, f);
        if (std::find(begin, end, static_cast<std::int64_t>(v)) == end || isCut(key))
        {
          continue;
        }
        auto seen = firstWithFace.emplace(key, static_cast<std::int64_t>(s));
        if (!seen.second)
        {
          parent[Find(parent, static_cast<std::int64_t>(s))] = Find(parent, seen.first->second);
        }
      }
    }
    // the group of the first cell keeps v; every other group gets a copy
    std::map<std::int64_t, std::int64_t> copyOfGroup;
    for (std::size_t s = 0; s < around.size(); ++s)
    {
      const std::int64_t group = Find(parent, static_cast<std::int64_t>(s));
      auto found = copyOfGroup.find(group);
      if (found == copyOfGroup.end())
      {
        const std::int64_t id = copyOfGroup.empty()
                                  ? static_cast<std::int64_t>(v)
                                  : static_cast<std::int64_t>(result.SourcePoint.size());
        if (id != static_cast<std::int64_t>(v))
        {
          result.SourcePoint.push_back(static_cast<std::int64_t>(v));
          ++result.Duplicated;
        }
        found = copyOfGroup.emplace(group, id).first;
      }
      if (found->second == static_cast<std::int64_t>(v))
      {
        continue;
      }
      const std::int64_t c = around[s];
      const auto begin =
        result.Cells.FacePoints.begin() + result.Cells.FaceOffsets[result.Cells.CellFaceOffsets[c]];
      const auto end = result.Cells.FacePoints.begin() +
                       result.Cells.FaceOffsets[result.Cells.CellFaceOffsets[c + 1]];
      std::replace(begin, end, static_cast<std::int64_t>(v), found->second);
    }
  }
  result.Cells.NumberOfPoints = result.SourcePoint.size();
  return result;
}

std::vector<std::int64_t> CellFragments(const VolumeCells& cells, std::int64_t& numberOfFragments)
{
  return ConnectedComponents(BuildCellGraph(cells, 3, 2), numberOfFragments);
}
} // namespace mgm
