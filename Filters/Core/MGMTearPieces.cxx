// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTearPieces.h"

#include "MGMError.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>

namespace mgm
{
std::vector<std::int64_t> UnionOverPieces(TearExchange& exchange, std::vector<std::int64_t> mine)
{
  std::vector<std::int64_t> all = exchange.AllGather(mine);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

namespace
{
/// A region's part as two flat arrays (integers and reals), and back; parts follow each
/// other in a gathered array.
void Pack(const TearRegionPart& part, std::vector<std::int64_t>& n, std::vector<double>& x)
{
  const VolumeCells& f = part.Faces;
  n.insert(n.end(),
    { part.Width,
      static_cast<std::int64_t>(part.NumberOfPoints()),
      static_cast<std::int64_t>(part.NumberOfCells()),
      static_cast<std::int64_t>(f.FaceOffsets.size() - 1),
      static_cast<std::int64_t>(f.FacePoints.size()),
      part.Positions.empty() ? 0 : 1 });
  auto ints = [&](const auto& values) { n.insert(n.end(), values.begin(), values.end()); };
  auto reals = [&](const auto& values) { x.insert(x.end(), values.begin(), values.end()); };
  ints(part.Points);
  ints(part.Ids);
  ints(part.SourcePoint);
  ints(part.DataPoint);
  ints(part.Changed);
  ints(part.Rim);
  for (const auto& e : part.Edges)
  {
    n.insert(n.end(), { e.A, e.B });
    x.push_back(e.T);
  }
  ints(part.Cells);
  ints(f.CellFaceOffsets);
  ints(f.FaceOffsets);
  ints(f.FacePoints);
  ints(part.SourceCell);
  ints(part.Alive);
  ints(part.FaceCrack);
  reals(part.Rest);
  reals(part.Weights);
  reals(part.Positions);
}

TearRegionPart Unpack(const std::int64_t*& n, const double*& x)
{
  TearRegionPart part;
  part.Width = static_cast<int>(n[0]);
  const auto points = static_cast<std::size_t>(n[1]), cells = static_cast<std::size_t>(n[2]);
  const auto faces = static_cast<std::size_t>(n[3]), facePoints = static_cast<std::size_t>(n[4]);
  const bool positions = n[5] != 0;
  n += 6;
  const auto w = static_cast<std::size_t>(part.Width);
  auto ints = [&](auto& values, std::size_t count)
  {
    values.assign(n, n + count);
    n += count;
  };
  auto reals = [&](std::vector<double>& values, std::size_t count)
  {
    values.assign(x, x + count);
    x += count;
  };
  ints(part.Points, points);
  ints(part.Ids, w * points);
  ints(part.SourcePoint, points);
  ints(part.DataPoint, points);
  ints(part.Changed, points);
  ints(part.Rim, points);
  for (std::size_t k = 0; k < points; ++k)
  {
    part.Edges.push_back({ n[0], n[1], *x++ });
    n += 2;
  }
  ints(part.Cells, cells);
  ints(part.Faces.CellFaceOffsets, cells + 1);
  ints(part.Faces.FaceOffsets, faces + 1);
  ints(part.Faces.FacePoints, facePoints);
  part.Faces.NumberOfPoints = points;
  ints(part.SourceCell, cells);
  ints(part.Alive, cells);
  ints(part.FaceCrack, faces);
  reals(part.Rest, 3 * points);
  reals(part.Weights, w * points);
  reals(part.Positions, positions ? 3 * points : 0);
  return part;
}

/// Collective: every piece's part of a region, merged.
TearRegionPart GatherRegion(TearExchange& exchange, const TearRegionPart& mine)
{
  std::vector<std::int64_t> n;
  std::vector<double> x;
  Pack(mine, n, x);
  const std::vector<std::int64_t> allN = exchange.AllGather(n);
  const std::vector<double> allX = exchange.AllGather(x);
  std::vector<TearRegionPart> parts;
  const std::int64_t* p = allN.data();
  const double* q = allX.data();
  while (p < allN.data() + allN.size())
  {
    parts.push_back(Unpack(p, q));
  }
  return MergeRegionParts(parts);
}

/// Collective: the region's cells of the piece, grown ring by ring across the pieces (a
/// point one piece reaches is reached on every piece that holds it).
std::vector<std::int64_t> PieceRegionCells(const TearPiece& piece,
  const std::vector<std::int64_t>& particles,
  int rings)
{
  const TearingMesh& mesh = *piece.Mesh;
  const TearPieceNumbering& numbering = *piece.Numbering;
  std::vector<char> cellIn, pointIn(mesh.NumberOfPoints(), 0);
  std::vector<std::int64_t> cells, front = AreaPoints(mesh, particles), next, reached;
  for (int ring = 0; ring <= rings; ++ring)
  {
    GrowRegion(mesh, front, cellIn, pointIn, cells, next);
    // the points reached here, by whole index, to the other pieces
    reached.clear();
    for (std::int64_t v : next)
    {
      reached.push_back(numbering.WholePoint[v]);
    }
    const std::vector<std::int64_t> all = UnionOverPieces(*piece.Exchange, reached);
    if (all.empty())
    {
      break; // (the same on every piece)
    }
    for (std::int64_t id : all)
    {
      const std::int64_t v = numbering.LocalPoint(id);
      if (v >= 0 && !pointIn[v])
      {
        pointIn[v] = 1;
        next.push_back(v);
      }
    }
    front.swap(next);
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

/// Where the tear put the new points and the changed points on an edge (the whole mesh's
/// timeline: on its edge, then a copy where its source is), for the region's points.
void PlacePoints(const TearRegionPart& region,
  const TearRegionPart& after,
  const std::vector<TearResult>& results,
  std::map<std::int64_t, std::array<double, 3>>& placed,
  const TearPiece& piece,
  const std::vector<double>& positions)
{
  std::map<std::int64_t, std::array<double, 3>> x; // whole index -> position
  for (std::size_t k = 0; k < region.NumberOfPoints(); ++k)
  {
    x[region.Points[k]] = {
      region.Positions[3 * k], region.Positions[3 * k + 1], region.Positions[3 * k + 2]
    };
  }
  // the ends outside the region: from the pieces that hold them
  std::vector<std::int64_t> ask;
  for (const TearResult& result : results)
  {
    for (std::size_t k = 0; k < after.NumberOfPoints(); ++k)
    {
      const auto& e = after.Edges[k];
      if (e.A >= 0 && std::binary_search(
                        result.ChangedPoints.begin(), result.ChangedPoints.end(), after.Points[k]))
      {
        for (std::int64_t end : { e.A, e.B })
        {
          if (!x.count(end))
          {
            ask.push_back(end);
          }
        }
      }
    }
  }
  std::sort(ask.begin(), ask.end());
  ask.erase(std::unique(ask.begin(), ask.end()), ask.end());
  std::vector<std::int64_t> ids;
  std::vector<double> values;
  for (std::int64_t id : ask)
  {
    const std::int64_t v = piece.Numbering->LocalPoint(id);
    if (v >= 0 && static_cast<std::size_t>(v) < positions.size() / 3)
    {
      ids.push_back(id);
      values.insert(values.end(), &positions[3 * v], &positions[3 * v] + 3);
    }
  }
  const std::vector<std::int64_t> allIds = piece.Exchange->AllGather(ids);
  const std::vector<double> allValues = piece.Exchange->AllGather(values);
  for (std::size_t k = 0; k < allIds.size(); ++k)
  {
    x.emplace(allIds[k],
      std::array<double, 3>{ allValues[3 * k], allValues[3 * k + 1], allValues[3 * k + 2] });
  }
  // tear after tear, as the whole mesh's timeline: on their edges, then the copies
  for (const TearResult& result : results)
  {
    for (std::size_t k = 0; k < after.NumberOfPoints(); ++k)
    {
      const auto& e = after.Edges[k];
      const std::int64_t v = after.Points[k];
      if (e.A < 0 ||
          !std::binary_search(result.ChangedPoints.begin(), result.ChangedPoints.end(), v))
      {
        continue;
      }
      if (!x.count(e.A) || !x.count(e.B))
      {
        throw Error("the ends of the edge of point " + std::to_string(v) + " are on no piece");
      }
      std::array<double, 3> p;
      for (int c = 0; c < 3; ++c)
      {
        p[c] = (1 - e.T) * x[e.A][c] + e.T * x[e.B][c];
      }
      x[v] = placed[v] = p;
    }
    for (const auto& copy : result.Copies)
    {
      x[copy.first] = placed[copy.first] = x.at(copy.second);
    }
  }
}
} // namespace

std::vector<TearResult> TearPieceByRegions(const TearPiece& piece,
  const std::vector<TearPlan>& plans,
  const double* restParticles,
  std::vector<double>& positions,
  TearRegionStatistics* statistics,
  int firstRings)
{
  TearingMesh& mesh = *piece.Mesh;
  TearPieceNumbering& numbering = *piece.Numbering;
  TearExchange& exchange = *piece.Exchange;
  const std::size_t numberOfParticles = mesh.NumberOfParticles();
  std::vector<std::int64_t> particles;
  for (const TearPlan& plan : plans)
  {
    const std::vector<std::int64_t> more = TearParticles(mesh, plan.GroupI, plan.GroupJ);
    particles.insert(particles.end(), more.begin(), more.end());
  }
  particles = UnionOverPieces(exchange, particles);
  if (plans.empty())
  {
    return {};
  }
  for (int rings = std::max(1, firstRings), attempt = 1;; ++attempt)
  {
    const std::vector<std::int64_t> cells = PieceRegionCells(piece, particles, rings);
    std::vector<std::int64_t> points, ids;
    for (std::int64_t c : cells)
    {
      mesh.Cells.CellPoints(static_cast<std::size_t>(c), ids);
      for (std::int64_t v : ids)
      {
        points.push_back(numbering.WholePoint[v]);
      }
    }
    const std::vector<std::int64_t> regionPoints = UnionOverPieces(exchange, points);
    const TearRegionPart before = GatherRegion(exchange,
      CutRegion(
        mesh, cells, numbering.WholePoint, numbering.WholeCell, regionPoints, positions.data()));
    std::vector<char> areaWhole(numberOfParticles, 1);
    for (std::int64_t p :
      UnionOverPieces(exchange, AreasNotIn(mesh, regionPoints, numbering.WholePoint)))
    {
      areaWhole[p] = 0;
    }
    TearingMesh region =
      RegionMesh(before, numberOfParticles, std::move(areaWhole), numbering.WholePoints);
    // the tears one after the other, until one leaves the region
    std::vector<TearResult> results;
    for (std::size_t k = 0; k < plans.size() && !region.LeftRegion && region.MissingAreas.empty();
         ++k)
    {
      results.push_back(region.Tear(plans[k].GroupI, plans[k].GroupJ, restParticles));
    }
    if (statistics)
    {
      *statistics = { attempt, before.NumberOfCells(), before.NumberOfPoints(), rings };
    }
    if (!region.LeftRegion && region.MissingAreas.empty())
    {
      const TearRegionPart after =
        TornRegion(before, region, numbering.WholePoints, numbering.WholeCells, results);
      std::map<std::int64_t, std::array<double, 3>> placed;
      PlacePoints(before, after, results, placed, piece, positions);
      WriteRegion(mesh, before, after, numbering);
      positions.resize(3 * mesh.NumberOfPoints(), 0.0);
      for (const auto& p : placed)
      {
        const std::int64_t v = numbering.LocalPoint(p.first);
        if (v >= 0)
        {
          std::copy(p.second.begin(), p.second.end(), &positions[3 * v]);
        }
      }
      return results;
    }
    NextRegion(region, before, particles, rings);
  }
}

namespace
{
/// The exchange of one process alone: its own values.
class Alone : public TearExchange
{
public:
  std::vector<std::int64_t> AllGather(const std::vector<std::int64_t>& mine) override
  {
    return mine;
  }
  std::vector<double> AllGather(const std::vector<double>& mine) override { return mine; }
};
} // namespace

TearResult TearByRegions(TearingMesh& mesh,
  const std::vector<std::int64_t>& groupI,
  const std::vector<std::int64_t>& groupJ,
  const double* restParticles,
  TearRegionStatistics* statistics)
{
  // the whole mesh, numbered as itself, is the one piece of the one process
  TearPieceNumbering numbering;
  numbering.WholePoint.resize(mesh.NumberOfPoints());
  std::iota(numbering.WholePoint.begin(), numbering.WholePoint.end(), 0);
  numbering.WholeCell.resize(mesh.Cells.NumberOfCells());
  std::iota(numbering.WholeCell.begin(), numbering.WholeCell.end(), 0);
  numbering.WholePoints = static_cast<std::int64_t>(mesh.NumberOfPoints());
  numbering.WholeCells = static_cast<std::int64_t>(mesh.Cells.NumberOfCells());
  numbering.OwnSourceCells = mesh.SourceCell;
  std::sort(numbering.OwnSourceCells.begin(), numbering.OwnSourceCells.end());
  numbering.OwnSourceCells.erase(
    std::unique(numbering.OwnSourceCells.begin(), numbering.OwnSourceCells.end()),
    numbering.OwnSourceCells.end());
  numbering.Index();
  Alone alone;
  std::vector<double> positions(3 * mesh.NumberOfPoints(), 0.0); // (not asked for)
  TearPlan plan;
  plan.GroupI = groupI;
  plan.GroupJ = groupJ;
  return TearPieceByRegions(
    { &mesh, &numbering, &alone }, { plan }, restParticles, positions, statistics)
    .front();
}

namespace
{
/// The three smallest distinct whole indices of face f's points, ascending (FaceKey's rule).
std::array<std::int64_t, 3> WholeFaceKey(const VolumeCells& cells,
  std::int64_t f,
  const std::vector<std::int64_t>& whole)
{
  std::array<std::int64_t, 3> key{ -1, -1, -1 };
  std::vector<std::int64_t> ids;
  for (std::int64_t k = cells.FaceOffsets[f]; k < cells.FaceOffsets[f + 1]; ++k)
  {
    ids.push_back(whole[cells.FacePoints[k]]);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::copy_n(ids.begin(), std::min<std::size_t>(3, ids.size()), key.begin());
  return key;
}

std::int64_t Root(std::map<std::int64_t, std::int64_t>& parent, std::int64_t a)
{
  while (parent.at(a) != a)
  {
    a = parent[a] = parent.at(parent[a]);
  }
  return a;
}
} // namespace

void PieceFaceConnectivity(const TearingMesh& mesh,
  const TearPieceNumbering& numbering,
  TearExchange& exchange,
  std::vector<std::int64_t>& fragments,
  std::int64_t& numberOfFragments,
  std::vector<std::int64_t>& boundaryFaces)
{
  const VolumeCells& cells = mesh.Cells;
  const std::vector<std::int64_t>& wholeCell = numbering.WholeCell;
  // the piece's own pieces, through the faces its cells share (FaceConnectivity)
  std::vector<std::pair<std::array<std::int64_t, 3>, std::int64_t>> faces; // (key, face)
  std::vector<std::int64_t> cellOfFace(cells.FaceOffsets.size() - 1, -1);
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    for (std::int64_t f = cells.CellFaceOffsets[c];
         mesh.Alive[c] && f < cells.CellFaceOffsets[c + 1];
         ++f)
    {
      faces.emplace_back(WholeFaceKey(cells, f, numbering.WholePoint), f);
      cellOfFace[f] = static_cast<std::int64_t>(c);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<std::int64_t> parent(cells.NumberOfCells());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::size_t> alone; // faces no other cell of the piece shares
  for (std::size_t a = 0; a < faces.size();)
  {
    std::size_t b = a + 1;
    for (; b < faces.size() && faces[b].first == faces[a].first; ++b)
    {
      const std::int64_t x = FindRoot(parent, cellOfFace[faces[a].second]);
      const std::int64_t y = FindRoot(parent, cellOfFace[faces[b].second]);
      parent[std::max(x, y)] = std::min(x, y);
    }
    if (b - a == 1)
    {
      alone.push_back(a);
    }
    a = b;
  }
  // each of the piece's pieces named by its first cell in the whole mesh's order
  std::vector<std::int64_t> first(cells.NumberOfCells(), -1);
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (mesh.Alive[c])
    {
      std::int64_t& f = first[FindRoot(parent, static_cast<std::int64_t>(c))];
      f = f < 0 ? wholeCell[c] : std::min(f, wholeCell[c]);
    }
  }
  // the faces alone here, with their piece's name, to every piece: the same key on two
  // pieces joins their pieces
  std::vector<std::int64_t> mine, names;
  for (std::size_t k : alone)
  {
    const auto& key = faces[k].first;
    mine.insert(
      mine.end(), { key[0], key[1], key[2], first[FindRoot(parent, cellOfFace[faces[k].second])] });
  }
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (mesh.Alive[c] &&
        FindRoot(parent, static_cast<std::int64_t>(c)) == static_cast<std::int64_t>(c))
    {
      names.push_back(first[c]);
    }
  }
  const std::vector<std::int64_t> all = exchange.AllGather(mine);
  const std::vector<std::int64_t> allNames = UnionOverPieces(exchange, names);
  std::map<std::int64_t, std::int64_t> joined; // name -> a smaller name of its fragment
  for (std::int64_t name : allNames)
  {
    joined[name] = name;
  }
  std::vector<std::pair<std::array<std::int64_t, 3>, std::int64_t>> shared;
  for (std::size_t k = 0; k + 3 < all.size(); k += 4)
  {
    shared.push_back({ { all[k], all[k + 1], all[k + 2] }, all[k + 3] });
  }
  std::sort(shared.begin(), shared.end());
  std::vector<std::array<std::int64_t, 3>> sharedKeys;
  for (std::size_t a = 0; a < shared.size();)
  {
    std::size_t b = a + 1;
    for (; b < shared.size() && shared[b].first == shared[a].first; ++b)
    {
      const std::int64_t x = Root(joined, shared[a].second), y = Root(joined, shared[b].second);
      joined[std::max(x, y)] = std::min(x, y);
    }
    if (b - a > 1)
    {
      sharedKeys.push_back(shared[a].first);
    }
    a = b;
  }
  // a fragment's label: its rank among the fragments in the order of their first cells
  std::map<std::int64_t, std::int64_t> label;
  for (std::int64_t name : allNames)
  {
    label.emplace(Root(joined, name), 0);
  }
  numberOfFragments = 0;
  for (auto& l : label)
  {
    l.second = numberOfFragments++;
  }
  fragments.assign(cells.NumberOfCells(), -1);
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (mesh.Alive[c])
    {
      fragments[c] = label.at(Root(joined, first[FindRoot(parent, static_cast<std::int64_t>(c))]));
    }
  }
  // the faces of the fragments' surfaces: shared by no other cell of any piece, or cracks
  boundaryFaces.clear();
  std::vector<char> isAlone(faces.size(), 0);
  for (std::size_t k : alone)
  {
    isAlone[k] = 1;
  }
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    const bool open =
      isAlone[k] && !std::binary_search(sharedKeys.begin(), sharedKeys.end(), faces[k].first);
    if (open || mesh.FaceCrack[faces[k].second])
    {
      boundaryFaces.push_back(faces[k].second);
    }
  }
  std::sort(boundaryFaces.begin(), boundaryFaces.end());
}
} // namespace mgm
