// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTear.h"

#include "MGMTearSession.h"

#include "MGMError.h"
#include "MGMGeometry.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <unordered_map>

namespace mgm
{
/// Cells of `stars` holding every point of [first, last), ascending.
void CellsWithAll(const PointStars& stars,
  const std::int64_t* first,
  const std::int64_t* last,
  std::vector<std::int64_t>& common)
{
  common.clear();
  if (last - first == 1)
  {
    common = stars[*first];
    std::sort(common.begin(), common.end());
    return;
  }
  // one pass over each star (tens of cells), not a search of the others for each cell: a
  // cell's mark says through how many of the points so far it has been reached, in this
  // call (its generation); the marks are kept between calls, on each thread
  thread_local std::vector<std::uint64_t> marks;
  thread_local std::uint32_t generation = 0;
  if (++generation == 0) // wrapped: no mark may look like this call's
  {
    std::fill(marks.begin(), marks.end(), 0);
    generation = 1;
  }
  const std::uint64_t call = static_cast<std::uint64_t>(generation) << 32;
  const auto count = static_cast<std::uint64_t>(last - first);
  for (std::uint64_t j = 1; j < count; ++j)
  {
    for (std::int64_t c : stars[first[j]])
    {
      if (static_cast<std::size_t>(c) >= marks.size())
      {
        marks.resize(static_cast<std::size_t>(c) + 1 + marks.size() / 2, 0);
      }
      std::uint64_t& mark = marks[c];
      if (j == 1 || mark == (call | (j - 1)))
      {
        mark = call | j;
      }
    }
  }
  for (std::int64_t c : stars[*first])
  {
    if (static_cast<std::size_t>(c) < marks.size() && marks[c] == (call | (count - 1)))
    {
      common.push_back(c);
    }
  }
  std::sort(common.begin(), common.end());
}

void TearingMesh::CellsWithAll(const std::int64_t* first,
  const std::int64_t* last,
  std::vector<std::int64_t>& common) const
{
  for (const std::int64_t* v = first; v != last; ++v)
  {
    this->StarOf(*v);
  }
  mgm::CellsWithAll(this->Stars, first, last, common);
}

double CellVolume(const VolumeCells& cells, std::size_t c, const double* points)
{
  // PolyhedronVolume's sum, in its order, on the cell's faces in place
  const std::int64_t* ids = cells.FacePoints.data();
  const double* apex = points + 3 * ids[cells.FaceOffsets[cells.CellFaceOffsets[c]]];
  double total = 0.0;
  for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
  {
    const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
    const double* p0 = points + 3 * ids[b];
    for (std::int64_t k = b + 1; k + 1 < e; ++k)
    {
      total += TetrahedronDeterminant(apex, p0, points + 3 * ids[k], points + 3 * ids[k + 1]);
    }
  }
  return total / 6.0;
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

namespace
{
/// Room to grow: the points and cells that tears add do not make the first tear copy the
/// whole mesh (a vector full to capacity reallocates on its first append).
std::size_t WithRoom(std::size_t size)
{
  return size + size / 16 + 256;
}

template<typename T>
std::vector<T> WithRoom(std::vector<T> v)
{
  v.reserve(WithRoom(v.size()));
  return v;
}

template<typename T>
void CopyWithRoom(const std::vector<T>& from, std::vector<T>& to)
{
  to.reserve(WithRoom(from.size()));
  to.assign(from.begin(), from.end());
}

VolumeCells WithRoom(const VolumeCells& cells)
{
  VolumeCells copy;
  copy.NumberOfPoints = cells.NumberOfPoints;
  CopyWithRoom(cells.CellFaceOffsets, copy.CellFaceOffsets);
  CopyWithRoom(cells.FaceOffsets, copy.FaceOffsets);
  CopyWithRoom(cells.FacePoints, copy.FacePoints);
  return copy;
}
} // namespace

TearingMesh::TearingMesh(const VolumeCells& cells,
  const double* restPoints,
  const std::int64_t* ids,
  const double* weights,
  int width,
  std::size_t numberOfParticles)
  : Cells(WithRoom(cells))
  , Alive(WithRoom(std::vector<char>(cells.NumberOfCells(), 1)))
  , SourceCell(WithRoom(std::vector<std::int64_t>(cells.NumberOfCells())))
  , SourcePoint(WithRoom(std::vector<std::int64_t>(cells.NumberOfPoints)))
  , DataPoint(WithRoom(std::vector<std::int64_t>(cells.NumberOfPoints)))
  , Rest(WithRoom(std::vector<double>(restPoints, restPoints + 3 * cells.NumberOfPoints)))
  , Ids(WithRoom(std::vector<std::int64_t>(ids, ids + cells.NumberOfPoints * width)))
  , Weights(WithRoom(std::vector<double>(cells.NumberOfPoints * width)))
  , Width(width)
  , Changed(WithRoom(std::vector<char>(cells.NumberOfPoints, 0)))
  , FaceCrack(WithRoom(std::vector<char>(cells.FaceOffsets.size() - 1, 0)))
  , Stars(WithRoom(BuildPointStars(cells)))
  , Areas(numberOfParticles)
  , MemberTable(cells.NumberOfPoints, IndexMap::Absent)
  , SideTable(cells.NumberOfPoints, IndexMap::Absent)
  , CellSideTable(cells.NumberOfCells(), IndexMap::Absent)
  , PieceTable(cells.NumberOfCells(), IndexMap::Absent)
  , Marks(cells.NumberOfPoints, 0)
  , CellMarks(cells.NumberOfCells(), 0)
{
  if (width < 1)
  {
    throw Error("the association has no particle per point");
  }
  std::iota(this->SourceCell.begin(), this->SourceCell.end(), 0);
  std::iota(this->SourcePoint.begin(), this->SourcePoint.end(), 0);
  std::iota(this->DataPoint.begin(), this->DataPoint.end(), 0);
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
  this->EdgeNeighbours(v, result);
  return result;
}

void TearingMesh::EdgeNeighbours(std::int64_t v, std::vector<std::int64_t>& result) const
{
  // each neighbour once (a stamp per point, new for each call: an edge is in several
  // faces and cells)
  if (this->NeighbourStamp.size() < this->NumberOfPoints())
  {
    this->NeighbourStamp.resize(this->NumberOfPoints(), 0);
  }
  const std::uint64_t stamp = ++this->NeighbourCalls;
  result.clear();
  auto add = [&](std::int64_t n)
  {
    if (this->NeighbourStamp[n] != stamp)
    {
      this->NeighbourStamp[n] = stamp;
      result.push_back(n);
    }
  };
  const auto& cells = this->Cells;
  for (std::int64_t c : this->StarOf(v))
  {
    const std::int64_t f0 = cells.CellFaceOffsets[c], f1 = cells.CellFaceOffsets[c + 1];
    const std::int64_t p0 = cells.FaceOffsets[f0];
    std::int64_t tetrahedron[4];
    if (f1 - f0 == 4 && cells.FaceOffsets[f1] - p0 == 12 &&
        TetrahedronPoints(&cells.FacePoints[p0], tetrahedron))
    {
      // every other point of a tetrahedron shares an edge with v
      for (std::int64_t n : tetrahedron)
      {
        if (n != v)
        {
          add(n);
        }
      }
      continue;
    }
    for (std::int64_t f = f0; f < f1; ++f)
    {
      const std::int64_t b = cells.FaceOffsets[f], n = cells.FaceOffsets[f + 1] - b;
      for (std::int64_t k = 0; k < n; ++k)
      {
        if (cells.FacePoints[b + k] == v)
        {
          add(cells.FacePoints[b + (k + 1) % n]);
          add(cells.FacePoints[b + (k + n - 1) % n]);
        }
      }
    }
  }
  std::sort(result.begin(), result.end());
}

TearingMesh::PointList TearingMesh::Neighbours(std::int64_t v)
{
  // grows only when points were added; the lists keep their storage when it grows
  if (this->NeighboursKnown.size() < this->NumberOfPoints())
  {
    this->NeighboursKnown.resize(this->NumberOfPoints(), 0);
    this->KnownNeighbours.resize(this->NumberOfPoints());
  }
  if (!this->NeighboursKnown[v])
  {
    this->EdgeNeighbours(v, this->KnownNeighbours[v]);
    this->NeighboursKnown[v] = 1;
  }
  const auto& known = this->KnownNeighbours[v];
  return { known.data(), known.data() + known.size() };
}

void TearingMesh::ForgetNeighbours(std::int64_t cell)
{
  // the cell's face points as they are (a point named by several faces: forgotten again)
  const auto& cells = this->Cells;
  const std::int64_t first = cells.FaceOffsets[cells.CellFaceOffsets[cell]];
  const std::int64_t last = cells.FaceOffsets[cells.CellFaceOffsets[cell + 1]];
  for (std::int64_t k = first; k < last; ++k)
  {
    const std::int64_t v = cells.FacePoints[k];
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

void TearingMesh::AppendPoint(const std::array<double, 3>& rest,
  std::int64_t source,
  std::int64_t from)
{
  const auto id = static_cast<std::int64_t>(this->Rest.size() / 3);
  const std::size_t w = static_cast<std::size_t>(this->Width);
  // copied first: a vector's own elements must not be inserted into it
  const std::vector<std::int64_t> ids(
    this->Ids.begin() + from * w, this->Ids.begin() + (from + 1) * w);
  const std::vector<double> weights(
    this->Weights.begin() + from * w, this->Weights.begin() + (from + 1) * w);
  this->Rest.insert(this->Rest.end(), rest.begin(), rest.end());
  this->SourcePoint.push_back(source);
  this->DataPoint.push_back(source >= 0 ? source : this->DataPoint[from]);
  this->Ids.insert(this->Ids.end(), ids.begin(), ids.end());
  this->Weights.insert(this->Weights.end(), weights.begin(), weights.end());
  this->Changed.push_back(1);
  for (const std::int64_t p : ids)
  {
    if (p >= 0)
    {
      this->Areas[p].push_back(id);
    }
  }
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
  TearSession session(*this, groupI, groupJ, restParticles);
  if (!session.FindAreas(groupI, groupJ) || !session.FindSides())
  {
    return session.Result;
  }
  session.MovePointsOnThePlane();
  session.FindCellsAcross();
  session.SplitCellsAcross();
  if (session.Unsew())
  {
    session.SeparateParticles();
  }
  else
  {
    // nothing separates (every crack kept sewn to a small piece), but the split cells'
    // new points are in the mesh: they must be placed and moved like the others
    for (auto v = session.FirstNew; v < static_cast<std::int64_t>(this->NumberOfPoints()); ++v)
    {
      session.Result.ChangedPoints.push_back(v);
    }
  }
  return session.Result;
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

} // namespace mgm
