// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMVolumeCells.h"

#include <algorithm>

namespace mgm
{
void DistinctPointsCentroid(std::vector<std::int64_t>& ids, const double* points, double* centroid)
{
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  double sum[3] = { 0, 0, 0 };
  for (std::int64_t id : ids)
  {
    for (int j = 0; j < 3; ++j)
    {
      sum[j] += points[3 * id + j];
    }
  }
  for (int j = 0; j < 3; ++j)
  {
    centroid[j] = sum[j] / static_cast<double>(ids.size());
  }
}

template<typename Id>
std::int64_t FixedSizeVolumeCells(const unsigned char* types,
  const Id* offsets,
  const Id* connectivity,
  std::size_t numberOfCells,
  const std::vector<CellTypeFaces>& tables,
  VolumeCells& cells,
  std::vector<std::int64_t>& cellIds)
{
  // the kept cells and where their faces and face points start: prefix sums by type
  std::vector<std::int64_t> faceCount(tables.size(), 0), pointCount(tables.size(), 0);
  for (std::size_t t = 0; t < tables.size(); ++t)
  {
    faceCount[t] = static_cast<std::int64_t>(tables[t].Faces.size());
    for (const auto& face : tables[t].Faces)
    {
      pointCount[t] += static_cast<std::int64_t>(face.size());
    }
  }
  // cell c's faces into cells, from its face `face` and face point `at` on
  auto fill = [&](std::size_t c, std::int64_t face, std::int64_t at)
  {
    const Id* pts = connectivity + offsets[c];
    for (const auto& local : tables[types[c]].Faces)
    {
      for (int i : local)
      {
        cells.FacePoints[at++] = static_cast<std::int64_t>(pts[i]);
      }
      cells.FaceOffsets[++face] = at;
    }
  };
  const auto n = static_cast<std::int64_t>(numberOfCells);
  const unsigned char first = numberOfCells > 0 ? types[0] : 0;
  if (numberOfCells > 0 && faceCount[first] > 0 &&
      std::all_of(types, types + numberOfCells, [first](unsigned char t) { return t == first; }))
  {
    // one volumetric type (a tetrahedral mesh): the starts are multiples, no prefix sums
    const std::int64_t faces = faceCount[first], facePoints = pointCount[first];
    const auto points = static_cast<std::int64_t>(tables[first].Points);
    std::int64_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > 4096)
    for (std::int64_t c = 0; c < n; ++c)
    {
      bad = offsets[c + 1] - offsets[c] != points ? std::min(bad, c) : bad;
    }
    if (bad < n)
    {
      return bad;
    }
    cellIds.resize(numberOfCells);
    cells.CellFaceOffsets.resize(numberOfCells + 1);
    cells.FaceOffsets.resize(numberOfCells * faces + 1);
    cells.FacePoints.resize(numberOfCells * facePoints);
    cells.CellFaceOffsets[0] = cells.FaceOffsets[0] = 0;
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::int64_t c = 0; c < n; ++c)
    {
      cellIds[c] = c;
      cells.CellFaceOffsets[c + 1] = (c + 1) * faces;
      fill(static_cast<std::size_t>(c), c * faces, c * facePoints);
    }
    return -1;
  }
  cellIds.clear();
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    const unsigned char type = types[c];
    if (faceCount[type] == 0)
    {
      continue;
    }
    if (static_cast<std::size_t>(offsets[c + 1] - offsets[c]) != tables[type].Points)
    {
      return static_cast<std::int64_t>(c);
    }
    cellIds.push_back(static_cast<std::int64_t>(c));
  }
  const auto kept = static_cast<std::int64_t>(cellIds.size());
  cells.CellFaceOffsets.assign(cellIds.size() + 1, 0);
  std::vector<std::int64_t> pointStart(cellIds.size() + 1, 0);
  for (std::int64_t k = 0; k < kept; ++k)
  {
    const unsigned char type = types[cellIds[k]];
    cells.CellFaceOffsets[k + 1] = cells.CellFaceOffsets[k] + faceCount[type];
    pointStart[k + 1] = pointStart[k] + pointCount[type];
  }
  cells.FaceOffsets.assign(static_cast<std::size_t>(cells.CellFaceOffsets.back()) + 1, 0);
  cells.FacePoints.resize(static_cast<std::size_t>(pointStart.back()));
#pragma omp parallel for schedule(static) if (kept > 4096)
  for (std::int64_t k = 0; k < kept; ++k)
  {
    fill(static_cast<std::size_t>(cellIds[k]), cells.CellFaceOffsets[k], pointStart[k]);
  }
  return -1;
}

void VolumeCentroids(const VolumeCells& cells, const double* points, std::vector<double>& centroids)
{
  const auto n = static_cast<std::int64_t>(cells.NumberOfCells());
  centroids.resize(3 * static_cast<std::size_t>(n));
#pragma omp parallel if (n > 4096)
  {
    std::vector<std::int64_t> ids;
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < n; ++c)
    {
      cells.CellPoints(static_cast<std::size_t>(c), ids);
      DistinctPointsCentroid(ids, points, &centroids[3 * c]);
    }
  }
}

#define MGM_FIXED_SIZE_VOLUME_CELLS(Id)                                                            \
  template std::int64_t FixedSizeVolumeCells<Id>(const unsigned char*,                             \
    const Id*,                                                                                     \
    const Id*,                                                                                     \
    std::size_t,                                                                                   \
    const std::vector<CellTypeFaces>&,                                                             \
    VolumeCells&,                                                                                  \
    std::vector<std::int64_t>&);
MGM_FIXED_SIZE_VOLUME_CELLS(std::int32_t)
MGM_FIXED_SIZE_VOLUME_CELLS(std::int64_t)
#undef MGM_FIXED_SIZE_VOLUME_CELLS
} // namespace mgm
