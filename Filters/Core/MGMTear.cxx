// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTear.h"

#include "MGMCellSplit.h"
#include "MGMError.h"
#include "MGMGeometry.h"
#include "MGMPointMap.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <unordered_map>

namespace mgm
{
namespace
{

/// Cells of `stars` holding every point of `points` (ascending).
std::vector<std::int64_t> CellsWithAll(const PointStars& stars,
  const std::vector<std::int64_t>& points)
{
  std::vector<std::int64_t> common = stars[points[0]];
  std::vector<std::int64_t> next;
  for (std::size_t k = 1; k < points.size() && !common.empty(); ++k)
  {
    std::vector<std::int64_t> other = stars[points[k]];
    std::sort(other.begin(), other.end());
    std::sort(common.begin(), common.end());
    next.clear();
    std::set_intersection(
      common.begin(), common.end(), other.begin(), other.end(), std::back_inserter(next));
    common.swap(next);
  }
  std::sort(common.begin(), common.end());
  return common;
}

std::vector<std::int64_t> FacePoints(const VolumeCells& cells, std::int64_t f)
{
  return { cells.FacePoints.begin() + cells.FaceOffsets[f],
    cells.FacePoints.begin() + cells.FaceOffsets[f + 1] };
}

/// The face of cell d with the same key as `key`, or -1.
std::int64_t FaceOfCell(const VolumeCells& cells,
  std::int64_t d,
  const std::array<std::int64_t, 3>& key)
{
  for (std::int64_t f = cells.CellFaceOffsets[d]; f < cells.CellFaceOffsets[d + 1]; ++f)
  {
    if (FaceKey(cells, f) == key)
    {
      return f;
    }
  }
  return -1;
}
/// Signed volume of a polyhedron (faces fanned to the first point of its first face).
template<typename Position>
double PolyhedronVolume(const std::vector<std::vector<std::int64_t>>& faces, Position position)
{
  const double* apex = position(faces[0][0]);
  double total = 0.0;
  for (const auto& face : faces)
  {
    const double* p0 = position(face[0]);
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
    {
      const double* p1 = position(face[i]);
      const double* p2 = position(face[i + 1]);
      double a[3], u[3], v[3];
      for (int k = 0; k < 3; ++k)
      {
        a[k] = p0[k] - apex[k];
        u[k] = p1[k] - apex[k];
        v[k] = p2[k] - apex[k];
      }
      total += a[0] * (u[1] * v[2] - u[2] * v[1]) - a[1] * (u[0] * v[2] - u[2] * v[0]) +
               a[2] * (u[0] * v[1] - u[1] * v[0]);
    }
  }
  return total / 6.0;
}

/// Both pieces turn the way their cell does, with a volume that is not negligible.
template<typename Position>
bool PiecesKeepOrientation(const VolumeCells& cells,
  std::int64_t c,
  const CellPieces& pieces,
  Position position)
{
  std::vector<std::vector<std::int64_t>> faces;
  for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
  {
    faces.push_back(FacePoints(cells, f));
  }
  const double whole = PolyhedronVolume(faces, position);
  for (const auto* piece : { &pieces.Negative, &pieces.Positive })
  {
    if (piece->size() < 4 || !(PolyhedronVolume(*piece, position) / whole > 1e-6))
    {
      return false;
    }
  }
  return true;
}
} // namespace

double CellVolume(const VolumeCells& cells, std::size_t c, const double* points)
{
  std::vector<std::vector<std::int64_t>> faces;
  for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
  {
    faces.push_back(FacePoints(cells, f));
  }
  return PolyhedronVolume(faces, [&](std::int64_t id) { return points + 3 * id; });
}

const char* FrontierName(Frontier frontier)
{
  switch (frontier)
  {
    case Frontier::NoCells:
      return "no cells";
    case Frontier::Shared:
      return "well-defined, shared points";
    case Frontier::Touching:
      return "well-defined, between points";
    case Frontier::Remapped:
      return "ill-defined, remapped";
    case Frontier::IllDefined:
      return "ill-defined";
  }
  return "";
}

TearingMesh::TearingMesh(const VolumeCells& cells,
  const double* restPoints,
  const std::int64_t* ids,
  const double* weights,
  int width,
  std::size_t numberOfParticles)
  : Cells(cells)
  , Alive(cells.NumberOfCells(), 1)
  , SourceCell(cells.NumberOfCells())
  , SourcePoint(cells.NumberOfPoints)
  , Rest(restPoints, restPoints + 3 * cells.NumberOfPoints)
  , Ids(ids, ids + cells.NumberOfPoints * width)
  , Weights(cells.NumberOfPoints * width)
  , Width(width)
  , Changed(cells.NumberOfPoints, 0)
  , FaceCrack(cells.FaceOffsets.size() - 1, 0)
  , Stars(BuildPointStars(cells))
  , Areas(numberOfParticles)
{
  if (width < 1)
  {
    throw Error("the association has no particle per point");
  }
  std::iota(this->SourceCell.begin(), this->SourceCell.end(), 0);
  std::iota(this->SourcePoint.begin(), this->SourcePoint.end(), 0);
  for (std::size_t i = 0; i < this->Ids.size(); ++i)
  {
    const std::int64_t id = this->Ids[i];
    if (id >= static_cast<std::int64_t>(numberOfParticles))
    {
      throw Error("point " + std::to_string(i / width) + " names particle index " +
                  std::to_string(id) + " of " + std::to_string(numberOfParticles));
    }
    this->Weights[i] = weights ? weights[i] : (id >= 0 ? 1.0 : 0.0);
    if (id >= 0)
    {
      this->Areas[id].push_back(static_cast<std::int64_t>(i / width));
    }
  }
}

std::vector<std::int64_t> TearingMesh::EdgeNeighbours(std::int64_t v) const
{
  std::vector<std::int64_t> result;
  for (std::int64_t c : this->Stars[v])
  {
    for (std::int64_t f = this->Cells.CellFaceOffsets[c]; f < this->Cells.CellFaceOffsets[c + 1];
         ++f)
    {
      const std::int64_t b = this->Cells.FaceOffsets[f], n = this->Cells.FaceOffsets[f + 1] - b;
      for (std::int64_t k = 0; k < n; ++k)
      {
        if (this->Cells.FacePoints[b + k] == v)
        {
          result.push_back(this->Cells.FacePoints[b + (k + 1) % n]);
          result.push_back(this->Cells.FacePoints[b + (k + n - 1) % n]);
        }
      }
    }
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

const std::vector<std::int64_t>& TearingMesh::Neighbours(std::int64_t v)
{
  // grows only when points were added, never inside a loop over a list it returned
  if (this->NeighboursKnown.size() < this->NumberOfPoints())
  {
    this->NeighboursKnown.resize(this->NumberOfPoints(), 0);
    this->KnownNeighbours.resize(this->NumberOfPoints());
  }
  if (!this->NeighboursKnown[v])
  {
    this->KnownNeighbours[v] = this->EdgeNeighbours(v);
    this->NeighboursKnown[v] = 1;
  }
  return this->KnownNeighbours[v];
}

void TearingMesh::ForgetNeighbours(std::int64_t cell)
{
  for (std::int64_t v : this->Cells.CellPoints(static_cast<std::size_t>(cell)))
  {
    if (static_cast<std::size_t>(v) < this->NeighboursKnown.size())
    {
      this->NeighboursKnown[v] = 0;
    }
  }
}

void TearingMesh::SetParticles(std::int64_t point, const std::int64_t* ids, const double* weights)
{
  std::int64_t* current = &this->Ids[point * this->Width];
  for (int k = 0; k < this->Width; ++k)
  {
    if (current[k] >= 0 && std::find(ids, ids + this->Width, current[k]) == ids + this->Width)
    {
      auto& area = this->Areas[current[k]];
      area.erase(std::find(area.begin(), area.end(), point));
    }
  }
  for (int k = 0; k < this->Width; ++k)
  {
    if (ids[k] >= 0 && std::find(current, current + this->Width, ids[k]) == current + this->Width)
    {
      this->Areas[ids[k]].push_back(point);
    }
  }
  std::copy_n(ids, this->Width, current);
  std::copy_n(weights, this->Width, &this->Weights[point * this->Width]);
}

TearResult TearingMesh::Tear(std::int64_t pi, std::int64_t pj, const double* restParticles)
{
  return this->Tear(
    std::vector<std::int64_t>{ pi }, std::vector<std::int64_t>{ pj }, restParticles);
}

TearResult TearingMesh::Tear(const std::vector<std::int64_t>& groupI,
  const std::vector<std::int64_t>& groupJ,
  const double* restParticles)
{
  TearResult result;
  const auto firstNew = static_cast<std::int64_t>(this->NumberOfPoints());
  const auto numberOfParticles = static_cast<std::int64_t>(this->Areas.size());
  const std::set<std::int64_t> inI(groupI.begin(), groupI.end()), inJ(groupJ.begin(), groupJ.end());
  for (std::int64_t p : groupI)
  {
    if (p < 0 || p >= numberOfParticles || inJ.count(p))
    {
      return result;
    }
  }
  for (std::int64_t p : groupJ)
  {
    if (p < 0 || p >= numberOfParticles)
    {
      return result;
    }
  }
  // The two influence areas: bit 1 for G_i, bit 2 for G_j.
  std::vector<PointMap::Entry> bits;
  for (int g = 0; g < 2; ++g)
  {
    for (std::int64_t p : g == 0 ? groupI : groupJ)
    {
      for (std::int64_t v : this->Areas[p])
      {
        bits.emplace_back(v, 1 << g);
      }
    }
  }
  const PointMap member = PointMap::OrOf(std::move(bits));
  bool hasI = false, hasJ = false;
  for (const auto& m : member)
  {
    hasI = hasI || (m.second & 1);
    hasJ = hasJ || (m.second & 2);
  }
  if (!hasI || !hasJ)
  {
    return result;
  }
  // the first particle of each group in a point's list
  auto firstOf = [&](std::int64_t v, const std::set<std::int64_t>& group)
  {
    for (int k = 0; k < this->Width; ++k)
    {
      if (group.count(this->Ids[v * this->Width + k]))
      {
        return this->Ids[v * this->Width + k];
      }
    }
    return *group.begin();
  };
  // < 0 on P_i's side of the plane between particles i and j
  auto bisector = [&](const double* x, std::int64_t i, std::int64_t j)
  {
    double di = 0, dj = 0;
    for (int k = 0; k < 3; ++k)
    {
      di += (x[k] - restParticles[3 * i + k]) * (x[k] - restParticles[3 * i + k]);
      dj += (x[k] - restParticles[3 * j + k]) * (x[k] - restParticles[3 * j + k]);
    }
    return di - dj;
  };
  // where the plane between the ends' particles crosses edge a (-1) b (+1), off its ends
  auto crossingParameter = [&](std::int64_t a, std::int64_t b, bool clamp)
  {
    const std::int64_t i = firstOf(a, inI), j = firstOf(b, inJ);
    const double fa = bisector(&this->Rest[3 * a], i, j), fb = bisector(&this->Rest[3 * b], i, j);
    const double t = fa <= 0.0 && fb >= 0.0 && fa < fb ? fa / (fa - fb) : 0.5;
    return clamp ? std::min(0.9, std::max(0.1, t)) : t;
  };
  auto crossingPoint = [&](std::int64_t a, std::int64_t b)
  {
    const double t = crossingParameter(a, b, true);
    std::array<double, 3> x;
    for (int k = 0; k < 3; ++k)
    {
      x[k] = (1 - t) * this->Rest[3 * a + k] + t * this->Rest[3 * b + k];
    }
    return x;
  };
  auto memberOf = [&](std::int64_t v) { return member.Get(v); };

  // Classify the frontier (paper 4.3).
  bool shared = false, onlyI = false, onlyJ = false;
  for (const auto& m : member)
  {
    shared = shared || m.second == 3;
    onlyI = onlyI || m.second == 1;
    onlyJ = onlyJ || m.second == 2;
  }
  bool wellDefined = onlyI && onlyJ;
  for (auto m = member.begin(); wellDefined && m != member.end(); ++m)
  {
    if (shared && m->second == 3)
    {
      // thin: every shared point is next to both exclusive parts (a single path, 4.1.a)
      int next = 0;
      for (std::int64_t n : this->Neighbours(m->first))
      {
        const int b = memberOf(n);
        next |= b == 1 ? 1 : b == 2 ? 2 : 0;
      }
      wellDefined = next == 3;
    }
  }
  PointMap side; // -1: P_i's, +1: P_j's, 0: both
  auto touching = [&]()
  {
    for (const auto& s : side)
    {
      if (s.second == -1)
      {
        for (std::int64_t n : this->Neighbours(s.first))
        {
          if (side.Get(n) == 1)
          {
            return true;
          }
        }
      }
    }
    return false;
  };
  for (const auto& m : member)
  {
    side[m.first] = m.second == 1 ? -1 : m.second == 2 ? 1 : 0;
  }
  result.Type = shared ? Frontier::Shared : Frontier::Touching;
  if (wellDefined && !shared && !touching())
  {
    wellDefined = false;
  }
  if (!wellDefined)
  {
    // the local remap (Figure 5): each point of G_i n G_j to the nearer of its particles
    for (auto& s : side)
    {
      const int m = memberOf(s.first);
      s.second =
        m == 1   ? -1
        : m == 2 ? 1
        : bisector(&this->Rest[3 * s.first], firstOf(s.first, inI), firstOf(s.first, inJ)) <= 0.0
          ? -1
          : 1;
    }
    // Areas that do not meet (Figure 5.2: other particles' points between them) grow by
    // a local flood, ring by ring through the mesh edges, until the two fronts meet; a
    // point takes the side it is reached from, the nearer particle's when both reach it
    // in one ring. No meeting within as many points as the areas hold: refused.
    std::vector<std::int64_t> front;
    for (const auto& s : side)
    {
      front.push_back(s.first);
    }
    const std::size_t limit = front.size();
    std::size_t grown = 0;
    bool met = touching();
    std::vector<PointMap::Entry> reached, ring;
    while (!met && !front.empty() && grown <= limit)
    {
      reached.clear();
      for (std::int64_t v : front)
      {
        for (std::int64_t n : this->Neighbours(v))
        {
          if (!side.Has(n))
          {
            reached.emplace_back(n, side.Get(v) < 0 ? 1 : 2);
          }
        }
      }
      const PointMap next = PointMap::OrOf(std::move(reached));
      ring.assign(next.begin(), next.end());
      reached.clear();
      front.clear();
      for (auto& r : ring)
      {
        const bool nearerI = bisector(&this->Rest[3 * r.first], *inI.begin(), *inJ.begin()) <= 0;
        r.second = r.second == 1 || (r.second == 3 && nearerI) ? -1 : 1;
        front.push_back(r.first);
      }
      side.Merge(ring);
      grown += ring.size();
      // only the new points can make the two sides meet
      for (std::size_t k = 0; k < ring.size() && !met; ++k)
      {
        for (std::int64_t n : this->Neighbours(ring[k].first))
        {
          met = met || side.Get(n) == -ring[k].second;
        }
      }
    }
    if (!met)
    {
      result.Type = Frontier::IllDefined;
      return result;
    }
    result.Type = Frontier::Remapped;
  }
  auto sideOf = [&](std::int64_t v) { return side.Get(v); };
  // A point that the plane between the particles passes (almost) through is on the
  // frontier: the separation goes through it (Figure 6.2), not through a sliver beside it.
  std::vector<std::int64_t> onPlane;
  for (const auto& s : side)
  {
    if (s.second == 0)
    {
      continue;
    }
    for (std::int64_t n : this->Neighbours(s.first))
    {
      if (sideOf(n) == -s.second)
      {
        const std::int64_t a = s.second < 0 ? s.first : n, b = s.second < 0 ? n : s.first;
        const double t = crossingParameter(a, b, false);
        if (s.second < 0 ? t < 0.1 : t > 0.9)
        {
          onPlane.push_back(s.first);
          break;
        }
      }
    }
  }
  for (std::int64_t v : onPlane)
  {
    side[v] = 0;
  }

  // The cells across the frontier and their split (Figure 6); crossings get temporary ids.
  // Where a cell cannot be split (hexahedra at the rim of a frontier inside the volume),
  // the frontier is moved onto the points: those of P_i's side next to P_j's become
  // shared (Figure 4.1), and the faces between then only need unsewing.
  std::map<std::int64_t, int> cellSide; // cells of the region and their side
  std::vector<std::int64_t> across;
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> crossingIndex;
  std::vector<CellPieces> pieces;
  std::map<std::int64_t, std::size_t> indexAcross;
  std::vector<char> valid;
  std::set<std::int64_t> snapped; // points of P_i's side moved onto the frontier
  for (int attempt = 0;; ++attempt)
  {
    std::vector<std::int64_t> candidates;
    candidates.clear();
    for (const auto& s : side)
    {
      candidates.insert(candidates.end(), this->Stars[s.first].begin(), this->Stars[s.first].end());
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    cellSide.clear();
    across.clear();
    crossingIndex.clear();
    indexAcross.clear();
    for (std::int64_t c : candidates)
    {
      int negative = 0, positive = 0, all = 0, bothParticles = 0;
      for (std::int64_t v : this->Cells.CellPoints(c))
      {
        const int s = sideOf(v);
        negative += s < 0;
        positive += s > 0;
        bothParticles += memberOf(v) != 0 && s == 0;
        ++all;
      }
      if (negative && positive)
      {
        across.push_back(c);
        cellSide[c] = 0;
      }
      else if (negative || positive)
      {
        cellSide[c] = negative ? -1 : 1;
      }
      else if (bothParticles == all)
      {
        // a cell all on the frontier goes to the side of its centroid
        double centroid[3] = { 0, 0, 0 };
        for (std::int64_t v : this->Cells.CellPoints(c))
        {
          for (int k = 0; k < 3; ++k)
          {
            centroid[k] += this->Rest[3 * v + k] / all;
          }
        }
        const std::int64_t v = this->Cells.CellPoints(c)[0];
        cellSide[c] = bisector(centroid, firstOf(v, inI), firstOf(v, inJ)) <= 0.0 ? -1 : 1;
      }
    }
    std::map<std::int64_t, std::array<double, 3>> temporaryPoint;
    auto temporaryCrossing = [&](std::int64_t a, std::int64_t b)
    {
      const auto found = crossingIndex.emplace(
        std::make_pair(a, b), static_cast<std::int64_t>(crossingIndex.size()));
      const std::int64_t id = -2 - found.first->second;
      if (found.second)
      {
        temporaryPoint[id] = crossingPoint(a, b);
      }
      return id;
    };
    auto position = [&](std::int64_t id)
    { return id < 0 ? temporaryPoint.at(id).data() : &this->Rest[3 * id]; };
    auto temporarySide = [&](std::int64_t v) { return v < 0 ? 0 : sideOf(v); };
    pieces.assign(across.size(), CellPieces());
    std::vector<std::int64_t> invalid;
    for (std::size_t k = 0; k < across.size(); ++k)
    {
      indexAcross[across[k]] = k;
      if (!SplitCell(this->Cells, across[k], temporarySide, temporaryCrossing, pieces[k]) ||
          !PiecesKeepOrientation(this->Cells, across[k], pieces[k], position))
      {
        invalid.push_back(across[k]);
      }
    }
    // A cell that cannot be split keeps its faces and edges whole: so must the cells that
    // share a face or an edge of it from one side to the other.
    valid.assign(across.size(), 1);
    for (std::int64_t c : invalid)
    {
      valid[indexAcross[c]] = 0;
    }
    while (!invalid.empty())
    {
      const std::int64_t c = invalid.back();
      invalid.pop_back();
      for (std::int64_t f = this->Cells.CellFaceOffsets[c]; f < this->Cells.CellFaceOffsets[c + 1];
           ++f)
      {
        const std::vector<std::int64_t> face = FacePoints(this->Cells, f);
        std::vector<std::vector<std::int64_t>> shared;
        bool negative = false, positive = false;
        for (std::size_t k = 0; k < face.size(); ++k)
        {
          const std::int64_t a = face[k], b = face[(k + 1) % face.size()];
          negative = negative || sideOf(a) < 0;
          positive = positive || sideOf(a) > 0;
          if (sideOf(a) * sideOf(b) == -1)
          {
            shared.push_back({ a, b });
          }
        }
        if (negative && positive)
        {
          shared.push_back(face);
        }
        for (const auto& points : shared)
        {
          for (std::int64_t d : CellsWithAll(this->Stars, points))
          {
            const auto found = indexAcross.find(d);
            if (found != indexAcross.end() && valid[found->second])
            {
              valid[found->second] = 0;
              invalid.push_back(d);
            }
          }
        }
      }
    }
    if (attempt == 1 || std::count(valid.begin(), valid.end(), 0) == 0)
    {
      break;
    }
    for (const auto& s : side)
    {
      if (s.second < 0)
      {
        for (std::int64_t n : this->Neighbours(s.first))
        {
          if (sideOf(n) > 0)
          {
            snapped.insert(s.first);
            break;
          }
        }
      }
    }
    for (std::int64_t v : snapped)
    {
      side[v] = 0;
    }
  }

  // The points inserted on the cut edges (Figure 4.2.b), on the plane between the
  // particles where it crosses the edge, kept off the edge's ends.
  std::map<std::int64_t, std::int64_t> realId; // temporary -> point
  std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> ends;
  std::vector<std::int64_t> used; // the temporary ids of the pieces kept
  for (std::size_t k = 0; k < across.size(); ++k)
  {
    if (!valid[k])
    {
      continue;
    }
    for (const auto& face : pieces[k].Negative)
    {
      for (std::int64_t id : face)
      {
        if (id < 0)
        {
          used.push_back(id);
        }
      }
    }
  }
  std::sort(used.begin(), used.end());
  for (const auto& e : crossingIndex)
  {
    const std::int64_t temporary = -2 - e.second;
    if (!std::binary_search(used.begin(), used.end(), temporary))
    {
      continue;
    }
    const std::int64_t a = e.first.first, b = e.first.second, id = this->NumberOfPoints();
    const std::array<double, 3> x = crossingPoint(a, b);
    this->Rest.insert(this->Rest.end(), x.begin(), x.end());
    this->Cells.NumberOfPoints++;
    this->SourcePoint.push_back(-1);
    this->Ids.insert(this->Ids.end(),
      this->Ids.begin() + a * this->Width,
      this->Ids.begin() + (a + 1) * this->Width);
    this->Weights.insert(this->Weights.end(),
      this->Weights.begin() + a * this->Width,
      this->Weights.begin() + (a + 1) * this->Width);
    this->Changed.push_back(1);
    this->Stars.emplace_back();
    for (int k = 0; k < this->Width; ++k)
    {
      if (this->Ids[id * this->Width + k] >= 0)
      {
        this->Areas[this->Ids[id * this->Width + k]].push_back(id);
      }
    }
    realId[temporary] = id;
    ends[id] = { a, b };
    this->Inserted[id] = { a, b, crossingParameter(a, b, true) };
    side[id] = 0;
    ++result.Inserted;
  }

  // Replace the split cells by their pieces.
  for (std::size_t k = 0; k < across.size(); ++k)
  {
    const std::int64_t c = across[k];
    if (!valid[k])
    {
      continue;
    }
    ++result.SplitCells;
    result.SourceCells.push_back(this->SourceCell[c]);
    this->Alive[c] = 0;
    this->ForgetNeighbours(c);
    cellSide.erase(c);
    for (std::int64_t v : this->Cells.CellPoints(c))
    {
      auto& star = this->Stars[v];
      star.erase(std::find(star.begin(), star.end(), c));
    }
    const std::int64_t firstFace = this->Cells.CellFaceOffsets[c];
    for (int s = 0; s < 2; ++s)
    {
      auto& faces = s == 0 ? pieces[k].Negative : pieces[k].Positive;
      const auto& parents = s == 0 ? pieces[k].NegativeParent : pieces[k].PositiveParent;
      const auto piece = static_cast<std::int64_t>(this->Cells.NumberOfCells());
      for (std::size_t f = 0; f < faces.size(); ++f)
      {
        for (std::int64_t& id : faces[f])
        {
          id = id < 0 ? realId.at(id) : id;
        }
        this->Cells.FacePoints.insert(
          this->Cells.FacePoints.end(), faces[f].begin(), faces[f].end());
        this->Cells.FaceOffsets.push_back(static_cast<std::int64_t>(this->Cells.FacePoints.size()));
        this->FaceCrack.push_back(parents[f] < 0 ? 0 : this->FaceCrack[firstFace + parents[f]]);
      }
      this->Cells.CellFaceOffsets.push_back(
        static_cast<std::int64_t>(this->Cells.FaceOffsets.size() - 1));
      this->Alive.push_back(1);
      this->SourceCell.push_back(this->SourceCell[c]);
      for (std::int64_t v : this->Cells.CellPoints(static_cast<std::size_t>(piece)))
      {
        this->Stars[v].push_back(piece);
      }
      this->ForgetNeighbours(piece);
      cellSide[piece] = s == 0 ? -1 : 1;
    }
  }
  for (std::size_t k = 0; k < across.size(); ++k)
  {
    if (!valid[k])
    {
      cellSide[across[k]] = 0; // the tip of the tear: not cut
    }
  }

  // The faces between the two sides, all of whose points are on the frontier (Figure 4.1).
  std::vector<std::int64_t> frontierPoints;
  for (const auto& cs : cellSide)
  {
    const std::int64_t c = cs.first;
    if (cs.second == 0)
    {
      continue;
    }
    for (std::int64_t f = this->Cells.CellFaceOffsets[c]; f < this->Cells.CellFaceOffsets[c + 1];
         ++f)
    {
      const std::vector<std::int64_t> face = FacePoints(this->Cells, f);
      if (std::any_of(face.begin(), face.end(), [&](std::int64_t v) { return sideOf(v) != 0; }))
      {
        continue;
      }
      const auto key = FaceKey(this->Cells, f);
      for (std::int64_t d : CellsWithAll(this->Stars, face))
      {
        const auto found = cellSide.find(d);
        if (d == c || found == cellSide.end() || found->second != -cs.second)
        {
          continue;
        }
        const std::int64_t g = FaceOfCell(this->Cells, d, key);
        if (g >= 0)
        {
          this->FaceCrack[f] = this->FaceCrack[g] = 1;
          frontierPoints.insert(frontierPoints.end(), face.begin(), face.end());
          result.SourceCells.push_back(this->SourceCell[c]);
        }
      }
    }
  }
  std::sort(frontierPoints.begin(), frontierPoints.end());
  frontierPoints.erase(
    std::unique(frontierPoints.begin(), frontierPoints.end()), frontierPoints.end());
  result.FrontierPoints = frontierPoints.size();

  // Unsew them; the copies keep their source's rest position and particles.
  for (std::int64_t v : frontierPoints)
  {
    for (std::int64_t c : this->Stars[v])
    {
      this->ForgetNeighbours(c); // their points may change
    }
  }
  const auto copies = UnsewAround(this->Cells, this->Stars, this->FaceCrack, frontierPoints);
  for (const auto& copy : copies)
  {
    const std::int64_t v = copy.second;
    for (int k = 0; k < 3; ++k)
    {
      this->Rest.push_back(this->Rest[3 * v + k]);
    }
    this->SourcePoint.push_back(this->SourcePoint[v]);
    this->Ids.insert(this->Ids.end(),
      this->Ids.begin() + v * this->Width,
      this->Ids.begin() + (v + 1) * this->Width);
    this->Weights.insert(this->Weights.end(),
      this->Weights.begin() + v * this->Width,
      this->Weights.begin() + (v + 1) * this->Width);
    this->Changed.push_back(1);
    for (int k = 0; k < this->Width; ++k)
    {
      if (this->Ids[copy.first * this->Width + k] >= 0)
      {
        this->Areas[this->Ids[copy.first * this->Width + k]].push_back(copy.first);
      }
    }
    if (ends.count(v))
    {
      ends[copy.first] = ends[v];
    }
    const auto inserted = this->Inserted.find(v);
    if (inserted != this->Inserted.end())
    {
      this->Inserted[copy.first] = inserted->second;
    }
    side[copy.first] = 0;
  }
  result.Duplicated = copies.size();
  result.Copies = copies;

  if (frontierPoints.empty())
  {
    return result; // nothing separates the two sides here: nothing changes
  }
  // Each side keeps its own particle (the local re-flood that cannot cross the cut).
  const auto width = static_cast<std::size_t>(this->Width);
  std::map<std::int64_t, std::vector<std::int64_t>> endIds;
  std::map<std::int64_t, std::vector<double>> endWeights;
  for (const auto& e : ends)
  {
    for (std::int64_t v : { e.second.first, e.second.second })
    {
      endIds[v].assign(this->Ids.begin() + v * width, this->Ids.begin() + (v + 1) * width);
      endWeights[v].assign(
        this->Weights.begin() + v * width, this->Weights.begin() + (v + 1) * width);
    }
  }
  for (const auto& s : side)
  {
    const std::int64_t v = s.first;
    int where = s.second;
    if (where == 0)
    {
      bool negative = false, positive = false;
      for (std::int64_t c : this->Stars[v])
      {
        const auto found = cellSide.find(c);
        negative = negative || (found != cellSide.end() && found->second < 0);
        positive = positive || (found != cellSide.end() && found->second > 0);
      }
      where = negative == positive ? 0 : negative ? -1 : 1;
    }
    std::vector<std::int64_t> ids(
      this->Ids.begin() + v * width, this->Ids.begin() + (v + 1) * width);
    std::vector<double> weights(
      this->Weights.begin() + v * width, this->Weights.begin() + (v + 1) * width);
    const auto end = ends.find(v);
    if (end != ends.end() && where > 0)
    {
      ids = endIds[end->second.second];
      weights = endWeights[end->second.second];
    }
    const std::set<std::int64_t>& own = where < 0 ? inI : inJ;
    const std::set<std::int64_t>& other = where < 0 ? inJ : inI;
    if (where != 0 &&
        std::any_of(ids.begin(), ids.end(), [&](std::int64_t p) { return own.count(p) > 0; }))
    {
      for (std::size_t k = 0; k < ids.size();)
      {
        if (other.count(ids[k]))
        {
          ids.erase(ids.begin() + k);
          ids.push_back(-1);
          weights.erase(weights.begin() + k);
          weights.push_back(0.0);
        }
        else
        {
          ++k;
        }
      }
    }
    const bool differs =
      !std::equal(ids.begin(), ids.end(), this->Ids.begin() + v * width) ||
      !std::equal(weights.begin(), weights.end(), this->Weights.begin() + v * width);
    if (differs)
    {
      this->SetParticles(v, ids.data(), weights.data());
      this->Changed[v] = 1;
    }
    if (differs || v >= firstNew)
    {
      result.ChangedPoints.push_back(v);
    }
  }
  // No particle reaches across the cut: every particle of the frontier keeps the part of
  // its area connected to it (the local re-flood); points left without a particle take
  // one from a neighbour on their side.
  std::set<std::int64_t> involved(inI);
  involved.insert(inJ.begin(), inJ.end());
  for (const auto& s : side)
  {
    for (std::size_t k = 0; k < width; ++k)
    {
      if (this->Ids[s.first * width + k] >= 0)
      {
        involved.insert(this->Ids[s.first * width + k]);
      }
    }
  }
  for (std::int64_t p : involved)
  {
    this->Reflood(p, restParticles, result.ChangedPoints);
  }
  std::sort(result.ChangedPoints.begin(), result.ChangedPoints.end());
  result.ChangedPoints.erase(std::unique(result.ChangedPoints.begin(), result.ChangedPoints.end()),
    result.ChangedPoints.end());
  std::sort(result.SourceCells.begin(), result.SourceCells.end());
  result.SourceCells.erase(
    std::unique(result.SourceCells.begin(), result.SourceCells.end()), result.SourceCells.end());
  return result;
}

void TearingMesh::Reflood(std::int64_t p,
  const double* restParticles,
  std::vector<std::int64_t>& changed)
{
  const std::vector<std::int64_t> area = this->Areas[p];
  if (area.size() < 2)
  {
    return;
  }
  // from the point of the area nearest to the particle, through the area only
  std::int64_t seed = area.front();
  for (std::int64_t v : area)
  {
    if (Distance(&this->Rest[3 * v], restParticles + 3 * p) <
        Distance(&this->Rest[3 * seed], restParticles + 3 * p))
    {
      seed = v;
    }
  }
  std::set<std::int64_t> inArea(area.begin(), area.end()), reached{ seed };
  std::vector<std::int64_t> front{ seed };
  while (!front.empty())
  {
    const std::int64_t v = front.back();
    front.pop_back();
    for (std::int64_t n : this->Neighbours(v))
    {
      if (inArea.count(n) && reached.insert(n).second)
      {
        front.push_back(n);
      }
    }
  }
  if (reached.size() == area.size())
  {
    return;
  }
  const auto w = static_cast<std::size_t>(this->Width);
  std::vector<std::int64_t> orphans;
  for (std::int64_t v : area)
  {
    if (reached.count(v))
    {
      continue;
    }
    std::vector<std::int64_t> ids(this->Ids.begin() + v * w, this->Ids.begin() + (v + 1) * w);
    std::vector<double> weights(this->Weights.begin() + v * w, this->Weights.begin() + (v + 1) * w);
    const auto k = std::find(ids.begin(), ids.end(), p) - ids.begin();
    ids.erase(ids.begin() + k);
    ids.push_back(-1);
    weights.erase(weights.begin() + k);
    weights.push_back(0.0);
    this->SetParticles(v, ids.data(), weights.data());
    this->Changed[v] = 1;
    changed.push_back(v);
    if (ids[0] < 0)
    {
      orphans.push_back(v);
    }
  }
  for (bool progress = true; progress && !orphans.empty();)
  {
    progress = false;
    for (auto o = orphans.begin(); o != orphans.end();)
    {
      std::int64_t taken = -1;
      for (std::int64_t n : this->Neighbours(*o))
      {
        if (this->Ids[n * w] >= 0)
        {
          taken = n;
          break;
        }
      }
      if (taken < 0)
      {
        ++o;
        continue;
      }
      std::vector<std::int64_t> ids(w, -1);
      std::vector<double> weights(w, 0.0);
      ids[0] = this->Ids[taken * w];
      weights[0] = this->Weights[taken * w];
      this->SetParticles(*o, ids.data(), weights.data());
      o = orphans.erase(o);
      progress = true;
    }
  }
  // a piece cut off with no particle of its own keeps following p
  for (std::int64_t v : orphans)
  {
    std::vector<std::int64_t> ids(w, -1);
    std::vector<double> weights(w, 0.0);
    ids[0] = p;
    weights[0] = 1.0;
    this->SetParticles(v, ids.data(), weights.data());
  }
}

void FaceConnectivity(const TearingMesh& mesh,
  std::vector<std::int64_t>& fragments,
  std::int64_t& numberOfFragments,
  std::vector<std::int64_t>& boundaryFaces)
{
  const VolumeCells& cells = mesh.Cells;
  std::vector<std::pair<std::array<std::int64_t, 3>, std::int64_t>> faces; // (key, face)
  std::vector<std::int64_t> cellOfFace(cells.FaceOffsets.size() - 1, -1);
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (!mesh.Alive[c])
    {
      continue;
    }
    for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
    {
      faces.emplace_back(FaceKey(cells, f), f);
      cellOfFace[f] = static_cast<std::int64_t>(c);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<std::int64_t> parent(cells.NumberOfCells());
  std::iota(parent.begin(), parent.end(), 0);
  boundaryFaces.clear();
  for (std::size_t a = 0; a < faces.size();)
  {
    std::size_t b = a + 1;
    while (b < faces.size() && faces[b].first == faces[a].first)
    {
      const std::int64_t x = FindRoot(parent, cellOfFace[faces[a].second]);
      const std::int64_t y = FindRoot(parent, cellOfFace[faces[b].second]);
      parent[std::max(x, y)] = std::min(x, y);
      ++b;
    }
    for (std::size_t k = a; k < b; ++k)
    {
      // a face no other cell shares, or a crack face whose points were not separated
      if (b - a == 1 || mesh.FaceCrack[faces[k].second])
      {
        boundaryFaces.push_back(faces[k].second);
      }
    }
    a = b;
  }
  std::sort(boundaryFaces.begin(), boundaryFaces.end());
  fragments.assign(cells.NumberOfCells(), -1);
  numberOfFragments = 0;
  std::vector<std::int64_t> label(cells.NumberOfCells(), -1);
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (mesh.Alive[c])
    {
      std::int64_t& root = label[FindRoot(parent, static_cast<std::int64_t>(c))];
      if (root < 0)
      {
        root = numberOfFragments++;
      }
      fragments[c] = root;
    }
  }
}

std::vector<ParticlePair> NeighbourPairs(const TearingMesh& mesh, const double* restParticles)
{
  const VolumeCells& cells = mesh.Cells;
  const int w = mesh.Width;
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  auto add = [&](std::int64_t a, std::int64_t b)
  {
    if (a >= 0 && b >= 0 && a != b)
    {
      pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
    if (pairs.size() > 1u << 22) // an edge is met once per face: keep the list short
    {
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    }
  };
  ForEachFaceSide(cells,
    mesh.Alive,
    [&](std::int64_t a, std::int64_t b) { add(mesh.Ids[a * w], mesh.Ids[b * w]); });
  for (std::size_t v = 0; w > 1 && v < mesh.NumberOfPoints(); ++v)
  {
    add(mesh.Ids[v * w], mesh.Ids[v * w + 1]);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<ParticlePair> result;
  for (const auto& p : pairs)
  {
    result.push_back(
      { p.first, p.second, Distance(restParticles + 3 * p.first, restParticles + 3 * p.second) });
  }
  return result;
}

namespace
{
/// Fill the kind and severity of an event of ratio r; false when no threshold is passed.
bool Measure(double r, double elongation, double compression, bool edge, TearEvent& event)
{
  event.Ratio = r;
  if (elongation > 0.0 && r > elongation)
  {
    event.Kind = edge ? EventKind::EdgeElongation : EventKind::ParticleElongation;
    event.Severity = r / elongation;
    return true;
  }
  if (compression > 0.0 && r < compression)
  {
    event.Kind = edge ? EventKind::EdgeCompression : EventKind::ParticleCompression;
    event.Severity = compression / std::max(r, 1e-12);
    return true;
  }
  return false;
}
} // namespace

void ParticleEvents(const std::vector<ParticlePair>& pairs,
  const double* current,
  double elongation,
  double compression,
  std::vector<TearEvent>& events,
  std::size_t& skipped)
{
  skipped = 0;
  for (const ParticlePair& p : pairs)
  {
    if (!(p.RestLength > 0.0))
    {
      ++skipped;
      continue;
    }
    TearEvent event;
    if (Measure(Distance(current + 3 * p.A, current + 3 * p.B) / p.RestLength,
          elongation,
          compression,
          false,
          event))
    {
      event.A = event.Pi = p.A;
      event.B = event.Pj = p.B;
      events.push_back(event);
    }
  }
}

void EdgeEvents(const TearingMesh& mesh,
  const double* current,
  double elongation,
  double compression,
  std::vector<TearEvent>& events)
{
  const VolumeCells& cells = mesh.Cells;
  const int w = mesh.Width;
  std::vector<TearEvent> found;
  ForEachFaceSide(cells,
    mesh.Alive,
    [&](std::int64_t a, std::int64_t b)
    {
      const std::int64_t u = std::min(a, b), v = std::max(a, b);
      const double rest = Distance(&mesh.Rest[3 * u], &mesh.Rest[3 * v]);
      TearEvent event;
      if (!(rest > 0.0) || !Measure(Distance(current + 3 * u, current + 3 * v) / rest,
                             elongation,
                             compression,
                             true,
                             event))
      {
        return;
      }
      const std::int64_t* iu = &mesh.Ids[u * w];
      const std::int64_t* iv = &mesh.Ids[v * w];
      for (int q = 0; q < w && event.Pi < 0; ++q)
      {
        event.Pi = iu[q] >= 0 && std::find(iv, iv + w, iu[q]) == iv + w ? iu[q] : -1;
      }
      for (int q = 0; q < w && event.Pj < 0; ++q)
      {
        event.Pj = iv[q] >= 0 && std::find(iu, iu + w, iv[q]) == iu + w ? iv[q] : -1;
      }
      if (event.Pi >= 0 && event.Pj >= 0)
      {
        event.A = u;
        event.B = v;
        found.push_back(event);
      }
    });
  std::sort(found.begin(),
    found.end(),
    [](const TearEvent& x, const TearEvent& y) { return std::tie(x.A, x.B) < std::tie(y.A, y.B); });
  found.erase(std::unique(found.begin(),
                found.end(),
                [](const TearEvent& x, const TearEvent& y) { return x.A == y.A && x.B == y.B; }),
    found.end());
  events.insert(events.end(), found.begin(), found.end());
}

void SortEvents(std::vector<TearEvent>& events)
{
  std::stable_sort(events.begin(),
    events.end(),
    [](const TearEvent& x, const TearEvent& y)
    {
      if (x.Severity != y.Severity)
      {
        return x.Severity > y.Severity;
      }
      return std::make_tuple(static_cast<int>(x.Kind), x.A, x.B) <
             std::make_tuple(static_cast<int>(y.Kind), y.A, y.B);
    });
}
std::vector<TearPlan> PlanTears(const std::vector<ParticlePair>& pairs,
  const std::set<std::pair<std::int64_t, std::int64_t>>& torn,
  const std::vector<TearEvent>& events,
  std::size_t numberOfParticles)
{
  std::vector<std::int64_t> parent(numberOfParticles);
  std::iota(parent.begin(), parent.end(), 0);
  for (const ParticlePair& p : pairs)
  {
    if (!torn.count({ std::min(p.A, p.B), std::max(p.A, p.B) }))
    {
      const std::int64_t a = FindRoot(parent, p.A), b = FindRoot(parent, p.B);
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<TearPlan> plans;
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> planOfPieces;
  for (std::size_t e = 0; e < events.size(); ++e)
  {
    const std::int64_t a = FindRoot(parent, events[e].Pi), b = FindRoot(parent, events[e].Pj);
    if (a == b)
    {
      plans.push_back({ { events[e].Pi }, { events[e].Pj }, { e } });
      continue;
    }
    const auto found = planOfPieces.emplace(std::make_pair(a, b), plans.size());
    if (found.second)
    {
      TearPlan plan;
      for (std::size_t p = 0; p < numberOfParticles; ++p)
      {
        const std::int64_t root = FindRoot(parent, static_cast<std::int64_t>(p));
        if (root == a)
        {
          plan.GroupI.push_back(static_cast<std::int64_t>(p));
        }
        else if (root == b)
        {
          plan.GroupJ.push_back(static_cast<std::int64_t>(p));
        }
      }
      plans.push_back(plan);
    }
    plans[found.first->second].Events.push_back(e);
  }
  return plans;
}
} // namespace mgm
