// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMUnsew.h"

#include <algorithm>
#include <numeric>

namespace mgm
{
namespace
{

bool FaceHasPoint(const VolumeCells& cells, std::int64_t f, std::int64_t v)
{
  const auto begin = cells.FacePoints.begin() + cells.FaceOffsets[f];
  const auto end = cells.FacePoints.begin() + cells.FaceOffsets[f + 1];
  return std::find(begin, end, v) != end;
}
} // namespace

PointStars BuildPointStars(const VolumeCells& cells, const std::vector<char>& alive)
{
  // counted first, so that each star is allocated once
  std::vector<std::int64_t> ids;
  auto forEachCellPoint = [&](auto visit)
  {
    for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
    {
      if (alive.empty() || alive[c])
      {
        cells.CellPoints(c, ids);
        for (std::int64_t id : ids)
        {
          visit(id, static_cast<std::int64_t>(c));
        }
      }
    }
  };
  std::vector<std::uint32_t> count(cells.NumberOfPoints, 0);
  forEachCellPoint([&](std::int64_t id, std::int64_t) { ++count[id]; });
  PointStars stars(cells.NumberOfPoints);
  for (std::size_t v = 0; v < stars.size(); ++v)
  {
    stars[v].reserve(count[v]);
  }
  forEachCellPoint([&](std::int64_t id, std::int64_t c) { stars[id].push_back(c); });
  return stars;
}

std::vector<std::pair<std::int64_t, std::int64_t>> UnsewAround(VolumeCells& cells,
  PointStars& stars,
  const std::vector<char>& faceCut,
  const std::vector<std::int64_t>& points)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> copies;
  std::vector<std::int64_t> parent, around, idOfGroup, kept; // reused from point to point
  // (key, position in the star, cut) of the faces at v
  std::vector<std::pair<std::array<std::int64_t, 3>, std::pair<std::int64_t, char>>> faces;
  for (std::int64_t v : points)
  {
    around.swap(stars[v]); // v's star is rebuilt below
    stars[v].clear();
    faces.clear();
    for (std::size_t s = 0; s < around.size(); ++s)
    {
      const std::int64_t c = around[s];
      for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
      {
        if (FaceHasPoint(cells, f, v))
        {
          faces.push_back({ FaceKey(cells, f), { static_cast<std::int64_t>(s), faceCut[f] } });
        }
      }
    }
    // a face is cut when either of its two sides says so
    std::sort(faces.begin(), faces.end());
    parent.resize(around.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t a = 0; a < faces.size();)
    {
      std::size_t b = a + 1;
      char cut = faces[a].second.second;
      while (b < faces.size() && faces[b].first == faces[a].first)
      {
        cut = static_cast<char>(cut | faces[b].second.second);
        ++b;
      }
      for (std::size_t k = a + 1; !cut && k < b; ++k)
      {
        parent[FindRoot(parent, faces[k].second.first)] = FindRoot(parent, faces[a].second.first);
      }
      a = b;
    }
    // the group of the first cell keeps v; every other group gets a copy
    idOfGroup.assign(around.size(), -1);
    kept.clear();
    for (std::size_t s = 0; s < around.size(); ++s)
    {
      const std::int64_t group = FindRoot(parent, static_cast<std::int64_t>(s));
      if (idOfGroup[group] < 0)
      {
        idOfGroup[group] = s == 0 ? v : static_cast<std::int64_t>(cells.NumberOfPoints++);
        if (s != 0)
        {
          copies.emplace_back(idOfGroup[group], v);
          stars.emplace_back();
        }
      }
      const std::int64_t id = idOfGroup[group];
      const std::int64_t c = around[s];
      if (id == v)
      {
        kept.push_back(c);
        continue;
      }
      stars[id].push_back(c);
      const auto begin = cells.FacePoints.begin() + cells.FaceOffsets[cells.CellFaceOffsets[c]];
      const auto end = cells.FacePoints.begin() + cells.FaceOffsets[cells.CellFaceOffsets[c + 1]];
      std::replace(begin, end, v, id);
    }
    stars[v].swap(kept);
  }
  return copies;
}

UnsewResult UnsewFaces(const VolumeCells& cells,
  const std::vector<std::array<std::int64_t, 3>>& cutFaces)
{
  std::vector<std::array<std::int64_t, 3>> cut(cutFaces);
  std::sort(cut.begin(), cut.end());
  UnsewResult result;
  result.Cells = cells;
  std::vector<char> faceCut(cells.FaceOffsets.size() - 1, 0);
  std::vector<std::int64_t> points;
  for (std::size_t f = 0; f < faceCut.size(); ++f)
  {
    if (std::binary_search(cut.begin(), cut.end(), FaceKey(cells, static_cast<std::int64_t>(f))))
    {
      faceCut[f] = 1;
      points.insert(points.end(),
        cells.FacePoints.begin() + cells.FaceOffsets[f],
        cells.FacePoints.begin() + cells.FaceOffsets[f + 1]);
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  PointStars stars = BuildPointStars(cells);
  const auto copies = UnsewAround(result.Cells, stars, faceCut, points);
  result.SourcePoint.resize(cells.NumberOfPoints);
  std::iota(result.SourcePoint.begin(), result.SourcePoint.end(), 0);
  for (const auto& copy : copies)
  {
    result.SourcePoint.push_back(copy.second);
  }
  result.Duplicated = copies.size();
  return result;
}

std::vector<std::int64_t> CellFragments(const VolumeCells& cells, std::int64_t& numberOfFragments)
{
  return ConnectedComponents(BuildCellGraph(cells, 3, 2), numberOfFragments);
}
} // namespace mgm
