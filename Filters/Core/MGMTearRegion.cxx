// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTearRegion.h"

#include "MGMError.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <string>

namespace mgm
{
/// What the region code reads and writes of a tearing mesh beyond its public members.
struct TearRegionAccess
{
  static const PointStars& Stars(const TearingMesh& mesh) { return mesh.Stars; }
  static PointStars& Stars(TearingMesh& mesh) { return mesh.Stars; }
  static const std::vector<std::int64_t>& Area(const TearingMesh& mesh, std::int64_t p)
  {
    return mesh.Areas[p];
  }
  static void SetParticles(TearingMesh& mesh,
    std::int64_t v,
    const std::int64_t* ids,
    const double* weights)
  {
    mesh.SetParticles(v, ids, weights);
  }
  static void AddToAreas(TearingMesh& mesh, std::int64_t v)
  {
    for (int k = 0; k < mesh.Width; ++k)
    {
      if (mesh.Ids[v * mesh.Width + k] >= 0)
      {
        mesh.Areas[mesh.Ids[v * mesh.Width + k]].push_back(v);
      }
    }
  }
  static void ForgetNeighbours(TearingMesh& mesh, std::int64_t c) { mesh.ForgetNeighbours(c); }
  static std::size_t NumberOfParticles(const TearingMesh& mesh) { return mesh.Areas.size(); }
};

namespace
{
std::int64_t WholeIndex(const std::vector<std::int64_t>& whole, std::int64_t local)
{
  return whole.empty() ? local : whole[local];
}

/// The index of `id` in the ascending list `ids`, or -1.
std::int64_t IndexIn(const std::vector<std::int64_t>& ids, std::int64_t id)
{
  const auto at = std::lower_bound(ids.begin(), ids.end(), id);
  return at != ids.end() && *at == id ? at - ids.begin() : -1;
}

/// Append cell c of `from` (faces in from's numbering) to `to`, each point through `map`.
template<typename Map>
void AppendCell(const VolumeCells& from, std::size_t c, VolumeCells& to, Map map)
{
  for (std::int64_t f = from.CellFaceOffsets[c]; f < from.CellFaceOffsets[c + 1]; ++f)
  {
    for (std::int64_t k = from.FaceOffsets[f]; k < from.FaceOffsets[f + 1]; ++k)
    {
      to.FacePoints.push_back(map(from.FacePoints[k]));
    }
    to.FaceOffsets.push_back(static_cast<std::int64_t>(to.FacePoints.size()));
  }
  to.CellFaceOffsets.push_back(static_cast<std::int64_t>(to.FaceOffsets.size() - 1));
}

/// Point v of `mesh` appended to `part` under whole index `id`.
void AppendPoint(const TearingMesh& mesh, std::int64_t v, std::int64_t id, TearRegionPart& part)
{
  const auto w = static_cast<std::size_t>(mesh.Width);
  part.Points.push_back(id);
  part.Rest.insert(part.Rest.end(), &mesh.Rest[3 * v], &mesh.Rest[3 * v] + 3);
  part.Ids.insert(part.Ids.end(), &mesh.Ids[w * v], &mesh.Ids[w * v] + w);
  part.Weights.insert(part.Weights.end(), &mesh.Weights[w * v], &mesh.Weights[w * v] + w);
  part.SourcePoint.push_back(mesh.SourcePoint[v]);
  part.DataPoint.push_back(mesh.DataPoint[v]);
  part.Changed.push_back(mesh.Changed[v]);
  const auto inserted = mesh.Inserted.find(v);
  part.Edges.push_back(
    inserted != mesh.Inserted.end() ? inserted->second : TearingMesh::EdgePoint{ -1, -1, 0.0 });
}
} // namespace

std::vector<std::int64_t> AreaPoints(const TearingMesh& mesh,
  const std::vector<std::int64_t>& particles)
{
  std::vector<std::int64_t> points;
  for (std::int64_t p : particles)
  {
    const auto& area = TearRegionAccess::Area(mesh, p);
    points.insert(points.end(), area.begin(), area.end());
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

void GrowRegion(const TearingMesh& mesh,
  const std::vector<std::int64_t>& front,
  std::vector<char>& cellIn,
  std::vector<char>& pointIn,
  std::vector<std::int64_t>& cells,
  std::vector<std::int64_t>& next)
{
  const PointStars& stars = TearRegionAccess::Stars(mesh);
  cellIn.resize(mesh.Cells.NumberOfCells(), 0);
  pointIn.resize(mesh.NumberOfPoints(), 0);
  next.clear();
  std::vector<std::int64_t> points;
  const std::size_t first = cells.size();
  for (std::int64_t v : front)
  {
    pointIn[v] = 1;
    for (std::int64_t c : stars[v])
    {
      if (!cellIn[c])
      {
        cellIn[c] = 1;
        cells.push_back(c);
      }
    }
  }
  for (std::size_t k = first; k < cells.size(); ++k)
  {
    mesh.Cells.CellPoints(static_cast<std::size_t>(cells[k]), points);
    for (std::int64_t v : points)
    {
      if (!pointIn[v])
      {
        pointIn[v] = 1;
        next.push_back(v);
      }
    }
  }
}

std::vector<std::int64_t> RegionCells(const TearingMesh& mesh,
  const std::vector<std::int64_t>& particles,
  int rings)
{
  std::vector<char> cellIn, pointIn;
  std::vector<std::int64_t> cells, front = AreaPoints(mesh, particles), next;
  for (int ring = 0; ring <= rings && !front.empty(); ++ring)
  {
    GrowRegion(mesh, front, cellIn, pointIn, cells, next);
    front.swap(next);
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::vector<std::int64_t> AreasNotIn(const TearingMesh& mesh,
  const std::vector<std::int64_t>& regionPoints,
  const std::vector<std::int64_t>& wholePoint)
{
  const PointStars& stars = TearRegionAccess::Stars(mesh);
  std::vector<std::int64_t> particles;
  for (std::size_t p = 0; p < TearRegionAccess::NumberOfParticles(mesh); ++p)
  {
    for (std::int64_t v : TearRegionAccess::Area(mesh, static_cast<std::int64_t>(p)))
    {
      if (!stars[v].empty() && IndexIn(regionPoints, WholeIndex(wholePoint, v)) < 0)
      {
        particles.push_back(static_cast<std::int64_t>(p));
        break;
      }
    }
  }
  return particles;
}

TearRegionPart CutRegion(const TearingMesh& mesh,
  const std::vector<std::int64_t>& cells,
  const std::vector<std::int64_t>& wholePoint,
  const std::vector<std::int64_t>& wholeCell,
  const std::vector<std::int64_t>& regionPoints,
  const double* positions)
{
  TearRegionPart part;
  part.Width = mesh.Width;
  std::vector<std::int64_t> points, ids;
  for (std::int64_t c : cells)
  {
    mesh.Cells.CellPoints(static_cast<std::size_t>(c), ids);
    points.insert(points.end(), ids.begin(), ids.end());
  }
  const PointStars& stars = TearRegionAccess::Stars(mesh);
  for (std::size_t v = 0; !regionPoints.empty() && v < mesh.NumberOfPoints(); ++v)
  {
    // the region's points that this part's other cells hold: on its rim
    if (!stars[v].empty() && std::binary_search(regionPoints.begin(),
                               regionPoints.end(),
                               WholeIndex(wholePoint, static_cast<std::int64_t>(v))))
    {
      points.push_back(static_cast<std::int64_t>(v));
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  for (std::int64_t v : points)
  {
    AppendPoint(mesh, v, WholeIndex(wholePoint, v), part);
    if (positions)
    {
      part.Positions.insert(part.Positions.end(), positions + 3 * v, positions + 3 * v + 3);
    }
    const bool inside = std::all_of(stars[v].begin(),
      stars[v].end(),
      [&](std::int64_t c) { return std::binary_search(cells.begin(), cells.end(), c); });
    part.Rim.push_back(inside ? 0 : 1);
  }
  for (std::int64_t c : cells)
  {
    part.Cells.push_back(WholeIndex(wholeCell, c));
    AppendCell(mesh.Cells,
      static_cast<std::size_t>(c),
      part.Faces,
      [&](std::int64_t v) { return WholeIndex(wholePoint, v); });
    part.SourceCell.push_back(mesh.SourceCell[c]);
    part.Alive.push_back(1);
    for (std::int64_t f = mesh.Cells.CellFaceOffsets[c]; f < mesh.Cells.CellFaceOffsets[c + 1]; ++f)
    {
      part.FaceCrack.push_back(mesh.FaceCrack[f]);
    }
  }
  part.Faces.NumberOfPoints = part.Points.size();
  return part;
}

TearRegionPart MergeRegionParts(const std::vector<TearRegionPart>& parts)
{
  TearRegionPart region;
  std::vector<std::tuple<std::int64_t, std::size_t, std::size_t>> points, cells; // (id, part, k)
  for (std::size_t r = 0; r < parts.size(); ++r)
  {
    region.Width = std::max(region.Width, parts[r].Width);
    for (std::size_t k = 0; k < parts[r].NumberOfPoints(); ++k)
    {
      points.emplace_back(parts[r].Points[k], r, k);
    }
    for (std::size_t k = 0; k < parts[r].NumberOfCells(); ++k)
    {
      cells.emplace_back(parts[r].Cells[k], r, k);
    }
  }
  std::sort(points.begin(), points.end());
  std::sort(cells.begin(), cells.end());
  const auto w = static_cast<std::size_t>(region.Width);
  for (std::size_t a = 0; a < points.size();)
  {
    const TearRegionPart& from = parts[std::get<1>(points[a])];
    const std::size_t k = std::get<2>(points[a]);
    if (static_cast<std::size_t>(from.Width) != w)
    {
      throw Error("the parts of a tear's region name different numbers of particles per point");
    }
    region.Points.push_back(std::get<0>(points[a]));
    region.Rest.insert(region.Rest.end(), &from.Rest[3 * k], &from.Rest[3 * k] + 3);
    region.Ids.insert(region.Ids.end(), &from.Ids[w * k], &from.Ids[w * k] + w);
    region.Weights.insert(region.Weights.end(), &from.Weights[w * k], &from.Weights[w * k] + w);
    region.SourcePoint.push_back(from.SourcePoint[k]);
    region.DataPoint.push_back(from.DataPoint[k]);
    region.Changed.push_back(from.Changed[k]);
    if (!from.Positions.empty())
    {
      region.Positions.insert(
        region.Positions.end(), &from.Positions[3 * k], &from.Positions[3 * k] + 3);
    }
    region.Edges.push_back(from.Edges[k]);
    char rim = 0;
    std::size_t b = a;
    for (; b < points.size() && std::get<0>(points[b]) == std::get<0>(points[a]); ++b)
    {
      rim = static_cast<char>(rim | parts[std::get<1>(points[b])].Rim[std::get<2>(points[b])]);
    }
    region.Rim.push_back(rim);
    a = b;
  }
  for (std::size_t a = 0; a < cells.size(); ++a)
  {
    if (a > 0 && std::get<0>(cells[a]) == std::get<0>(cells[a - 1]))
    {
      continue; // a cell two pieces hold (a ghost cell): once
    }
    const TearRegionPart& from = parts[std::get<1>(cells[a])];
    const std::size_t k = std::get<2>(cells[a]);
    region.Cells.push_back(std::get<0>(cells[a]));
    AppendCell(from.Faces, k, region.Faces, [](std::int64_t v) { return v; });
    for (std::int64_t f = from.Faces.CellFaceOffsets[k]; f < from.Faces.CellFaceOffsets[k + 1]; ++f)
    {
      region.FaceCrack.push_back(from.FaceCrack[f]);
    }
    region.SourceCell.push_back(from.SourceCell[k]);
    region.Alive.push_back(from.Alive[k]);
  }
  region.Faces.NumberOfPoints = region.Points.size();
  std::vector<std::int64_t> used(region.Faces.FacePoints);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  if (used != region.Points)
  {
    throw Error("the parts of a tear's region list points that none of their cells holds");
  }
  return region;
}

TearingMesh RegionMesh(const TearRegionPart& region,
  std::size_t numberOfParticles,
  std::vector<char> areaWhole,
  std::int64_t wholePoints)
{
  // the faces in the region's numbering
  VolumeCells cells = region.Faces;
  cells.NumberOfPoints = region.NumberOfPoints();
  for (std::int64_t& v : cells.FacePoints)
  {
    const std::int64_t local = IndexIn(region.Points, v);
    if (local < 0)
    {
      throw Error("a cell of a tear's region names point " + std::to_string(v) +
                  ", which the region does not hold");
    }
    v = local;
  }
  TearingMesh mesh(cells,
    region.Rest.data(),
    region.Ids.data(),
    region.Weights.data(),
    region.Width,
    numberOfParticles);
  mesh.SourceCell = region.SourceCell;
  mesh.SourcePoint = region.SourcePoint;
  mesh.DataPoint = region.DataPoint;
  mesh.Changed = region.Changed;
  mesh.FaceCrack = region.FaceCrack;
  for (std::size_t v = 0; v < region.NumberOfPoints(); ++v)
  {
    if (region.Edges[v].A >= 0)
    {
      mesh.Inserted[static_cast<std::int64_t>(v)] = region.Edges[v];
    }
  }
  mesh.Rim = region.Rim;
  mesh.AreaWhole = std::move(areaWhole);
  mesh.WholePoint = region.Points;
  mesh.WholeNewPoint = wholePoints;
  return mesh;
}

TearRegionPart TornRegion(const TearRegionPart& region,
  const TearingMesh& torn,
  std::int64_t wholePoints,
  std::int64_t wholeCells,
  std::vector<TearResult>& results)
{
  const auto oldPoints = static_cast<std::int64_t>(region.NumberOfPoints());
  const auto oldCells = static_cast<std::int64_t>(region.NumberOfCells());
  auto pointId = [&](std::int64_t v)
  { return v < oldPoints ? region.Points[v] : wholePoints + (v - oldPoints); };
  TearRegionPart after;
  after.Width = torn.Width;
  for (std::size_t v = 0; v < torn.NumberOfPoints(); ++v)
  {
    AppendPoint(torn, static_cast<std::int64_t>(v), pointId(static_cast<std::int64_t>(v)), after);
    after.Rim.push_back(v < region.Rim.size() ? region.Rim[v] : 0);
  }
  for (std::size_t c = 0; c < torn.Cells.NumberOfCells(); ++c)
  {
    const auto k = static_cast<std::int64_t>(c);
    after.Cells.push_back(k < oldCells ? region.Cells[c] : wholeCells + (k - oldCells));
    AppendCell(torn.Cells, c, after.Faces, pointId);
    after.SourceCell.push_back(torn.SourceCell[c]);
    after.Alive.push_back(torn.Alive[c]);
    for (std::int64_t f = torn.Cells.CellFaceOffsets[c]; f < torn.Cells.CellFaceOffsets[c + 1]; ++f)
    {
      after.FaceCrack.push_back(torn.FaceCrack[f]);
    }
  }
  after.Faces.NumberOfPoints = after.Points.size();
  for (TearResult& result : results)
  {
    for (std::int64_t& v : result.ChangedPoints)
    {
      v = pointId(v);
    }
    for (auto& copy : result.Copies)
    {
      copy = { pointId(copy.first), pointId(copy.second) };
    }
  }
  return after;
}

std::int64_t TearPieceNumbering::LocalPoint(std::int64_t v) const
{
  const auto at = std::lower_bound(
    this->PointIndex.begin(), this->PointIndex.end(), std::make_pair(v, std::int64_t(-1)));
  return at != this->PointIndex.end() && at->first == v ? at->second : -1;
}

std::int64_t TearPieceNumbering::LocalCell(std::int64_t c) const
{
  const auto at = std::lower_bound(
    this->CellIndex.begin(), this->CellIndex.end(), std::make_pair(c, std::int64_t(-1)));
  return at != this->CellIndex.end() && at->first == c ? at->second : -1;
}

void TearPieceNumbering::Index()
{
  // (a whole index two points of the piece share: the first of them)
  for (int kind = 0; kind < 2; ++kind)
  {
    const auto& whole = kind == 0 ? this->WholePoint : this->WholeCell;
    auto& index = kind == 0 ? this->PointIndex : this->CellIndex;
    index.clear();
    for (std::size_t k = 0; k < whole.size(); ++k)
    {
      index.emplace_back(whole[k], static_cast<std::int64_t>(k));
    }
    std::sort(index.begin(), index.end());
    index.erase(std::unique(index.begin(),
                  index.end(),
                  [](const std::pair<std::int64_t, std::int64_t>& a,
                    const std::pair<std::int64_t, std::int64_t>& b) { return a.first == b.first; }),
      index.end());
  }
}

void WriteRegion(TearingMesh& mesh,
  const TearRegionPart& before,
  const TearRegionPart& after,
  TearPieceNumbering& piece)
{
  const auto w = static_cast<std::size_t>(mesh.Width);
  PointStars& stars = TearRegionAccess::Stars(mesh);
  // the whole mesh's indices before this tear: the new points and cells come after
  const std::int64_t firstNewPoint = piece.WholePoints, firstNewCell = piece.WholeCells;
  auto localPoint = [&](std::int64_t v) { return piece.LocalPoint(v); };
  // the piece keeps the region's cells it holds and the new cells of its original cells,
  // with the new points they use
  std::vector<char> kept(after.NumberOfCells(), 0), used(after.NumberOfPoints(), 0);
  std::vector<std::int64_t> touched, ids;
  for (std::size_t k = 0; k < after.NumberOfCells(); ++k)
  {
    kept[k] = after.Cells[k] < firstNewCell
                ? piece.LocalCell(after.Cells[k]) >= 0
                : std::binary_search(
                    piece.OwnSourceCells.begin(), piece.OwnSourceCells.end(), after.SourceCell[k]);
    for (std::int64_t i = after.Faces.FaceOffsets[after.Faces.CellFaceOffsets[k]];
         kept[k] && i < after.Faces.FaceOffsets[after.Faces.CellFaceOffsets[k + 1]];
         ++i)
    {
      used[IndexIn(after.Points, after.Faces.FacePoints[i])] = 1;
    }
  }
  // the region's cells leave the stars of the points they had
  for (std::int64_t cell : before.Cells)
  {
    const std::int64_t c = piece.LocalCell(cell);
    if (c < 0)
    {
      continue;
    }
    mesh.Cells.CellPoints(static_cast<std::size_t>(c), ids);
    for (std::int64_t v : ids)
    {
      auto& star = stars[v];
      star.erase(std::remove(star.begin(), star.end(), c), star.end());
      touched.push_back(v);
    }
    TearRegionAccess::ForgetNeighbours(mesh, c);
  }
  // the points: their particles, and the new ones after the piece's
  for (std::size_t k = 0; k < after.NumberOfPoints(); ++k)
  {
    const std::int64_t* pointIds = &after.Ids[w * k];
    const double* pointWeights = &after.Weights[w * k];
    if (after.Points[k] < firstNewPoint)
    {
      const std::int64_t v = localPoint(after.Points[k]);
      if (v >= 0)
      {
        TearRegionAccess::SetParticles(mesh, v, pointIds, pointWeights);
        mesh.Changed[v] = after.Changed[k];
      }
      continue;
    }
    if (!used[k])
    {
      continue;
    }
    const auto v = static_cast<std::int64_t>(mesh.NumberOfPoints());
    mesh.Rest.insert(mesh.Rest.end(), &after.Rest[3 * k], &after.Rest[3 * k] + 3);
    mesh.Ids.insert(mesh.Ids.end(), pointIds, pointIds + w);
    mesh.Weights.insert(mesh.Weights.end(), pointWeights, pointWeights + w);
    mesh.SourcePoint.push_back(after.SourcePoint[k]);
    mesh.DataPoint.push_back(after.DataPoint[k]);
    mesh.Changed.push_back(after.Changed[k]);
    mesh.Cells.NumberOfPoints++;
    stars.emplace_back();
    TearRegionAccess::AddToAreas(mesh, v);
    if (after.Edges[k].A >= 0)
    {
      mesh.Inserted[v] = after.Edges[k];
    }
    piece.WholePoint.push_back(after.Points[k]);
    piece.PointIndex.emplace_back(after.Points[k], v); // (ascending: after the others)
  }
  // the cells: the region's own in place (a tear renames their points or kills them),
  // the new ones after the piece's
  for (std::size_t k = 0; k < after.NumberOfCells(); ++k)
  {
    if (!kept[k])
    {
      continue;
    }
    const std::int64_t f0 = after.Faces.CellFaceOffsets[k], f1 = after.Faces.CellFaceOffsets[k + 1];
    const std::int64_t p0 = after.Faces.FaceOffsets[f0], p1 = after.Faces.FaceOffsets[f1];
    std::int64_t c = after.Cells[k];
    if (c < firstNewCell)
    {
      c = piece.LocalCell(c);
      const std::int64_t g0 = mesh.Cells.CellFaceOffsets[c];
      const std::int64_t g1 = mesh.Cells.CellFaceOffsets[c + 1];
      if (g1 - g0 != f1 - f0 || mesh.Cells.FaceOffsets[g1] - mesh.Cells.FaceOffsets[g0] != p1 - p0)
      {
        throw Error(
          "a torn region's cell " + std::to_string(after.Cells[k]) + " changed its faces' shape");
      }
      for (std::int64_t i = 0; i < p1 - p0; ++i)
      {
        const std::int64_t v = localPoint(after.Faces.FacePoints[p0 + i]);
        if (v < 0)
        {
          throw Error("a torn region's cell " + std::to_string(after.Cells[k]) + " names point " +
                      std::to_string(after.Faces.FacePoints[p0 + i]) + ", which its piece lacks");
        }
        mesh.Cells.FacePoints[mesh.Cells.FaceOffsets[g0] + i] = v;
      }
      std::copy_n(&after.FaceCrack[f0], f1 - f0, &mesh.FaceCrack[g0]);
      mesh.Alive[c] = after.Alive[k];
    }
    else
    {
      piece.WholeCell.push_back(c);
      c = static_cast<std::int64_t>(mesh.Cells.NumberOfCells());
      piece.CellIndex.emplace_back(piece.WholeCell.back(), c);
      AppendCell(after.Faces, k, mesh.Cells, localPoint);
      mesh.FaceCrack.insert(mesh.FaceCrack.end(), &after.FaceCrack[f0], &after.FaceCrack[f1]);
      mesh.Alive.push_back(after.Alive[k]);
      mesh.SourceCell.push_back(after.SourceCell[k]);
    }
    if (after.Alive[k])
    {
      mesh.Cells.CellPoints(static_cast<std::size_t>(c), ids);
      for (std::int64_t v : ids)
      {
        stars[v].push_back(c);
        touched.push_back(v);
      }
    }
    TearRegionAccess::ForgetNeighbours(mesh, c);
  }
  // stars ascending, as a tear keeps them
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (std::int64_t v : touched)
  {
    std::sort(stars[v].begin(), stars[v].end());
  }
  piece.WholePoints += static_cast<std::int64_t>(after.NumberOfPoints() - before.NumberOfPoints());
  piece.WholeCells += static_cast<std::int64_t>(after.NumberOfCells() - before.NumberOfCells());
}

std::vector<std::int64_t> TearParticles(const TearingMesh& mesh,
  const std::vector<std::int64_t>& groupI,
  const std::vector<std::int64_t>& groupJ)
{
  std::set<std::int64_t> particles(groupI.begin(), groupI.end());
  particles.insert(groupJ.begin(), groupJ.end());
  std::set<std::int64_t> all(particles);
  const auto w = static_cast<std::size_t>(mesh.Width);
  for (std::int64_t p : particles)
  {
    if (p < 0 || static_cast<std::size_t>(p) >= TearRegionAccess::NumberOfParticles(mesh))
    {
      continue;
    }
    for (std::int64_t v : TearRegionAccess::Area(mesh, p))
    {
      for (std::size_t k = 0; k < w && mesh.Ids[w * v + k] >= 0; ++k)
      {
        all.insert(mesh.Ids[w * v + k]);
      }
    }
  }
  return { all.begin(), all.end() };
}

void NextRegion(const TearingMesh& region,
  const TearRegionPart& before,
  std::vector<std::int64_t>& particles,
  int& rings)
{
  const std::size_t known = particles.size();
  // the missing areas, and those of every particle of the region's points: the ones next
  // to the areas (a tear that reads one area beyond reads its neighbours' too, most often:
  // one larger region rather than many)
  particles.insert(particles.end(), region.MissingAreas.begin(), region.MissingAreas.end());
  for (std::size_t k = 0; !region.MissingAreas.empty() && k < before.Ids.size(); ++k)
  {
    if (before.Ids[k] >= 0)
    {
      particles.push_back(before.Ids[k]);
    }
  }
  std::sort(particles.begin(), particles.end());
  particles.erase(std::unique(particles.begin(), particles.end()), particles.end());
  if (!region.LeftRegion && particles.size() == known)
  {
    throw Error("a tear's region misses an area it holds whole"); // (a bug, not an input)
  }
  // (a tear that read an area not held whole may have left the region through it: the
  // areas first, more rings only if it leaves again)
  rings = region.LeftRegion && region.MissingAreas.empty() ? 2 * rings : rings;
}

} // namespace mgm
