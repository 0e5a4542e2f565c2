// SPDX-License-Identifier: GPL-3.0-or-later
// The cut (paper 4.3, Figure 6): the cells across the frontier are split by the plane
// between the particles (MGMCellSplit), points are inserted where the plane crosses their
// edges (Figure 4.2.b), and the pieces replace the cells. Where a cell cannot be split
// (hexahedra at the rim of a frontier inside the volume), the frontier moves onto the
// points: those of P_i's side next to P_j's become shared (Figure 4.1).
#include "MGMTearSession.h"

#include <algorithm>

namespace mgm
{
namespace
{
/// Both pieces turn the way their cell does, with a volume that is not negligible.
template<typename Position>
bool PiecesKeepOrientation(const VolumeCells& cells,
  std::int64_t c,
  const CellPieces& pieces,
  const double* rest,
  Position position)
{
  const double whole = CellVolume(cells, static_cast<std::size_t>(c), rest);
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

void TearSession::SideCellsAround()
{
  // the cells of the region's points: across (0) or on one side
  const std::vector<std::int64_t>& candidates = this->CellsAround();
  this->CellSide.Clear();
  this->Across.clear();
  this->CrossingIndex.clear();
  std::vector<std::int64_t> points;
  for (std::int64_t c : candidates)
  {
    int negative = 0, positive = 0, all = 0, bothParticles = 0;
    this->Mesh.Cells.CellPoints(c, points);
    for (std::int64_t v : points)
    {
      const int s = this->SideOf(v);
      negative += s < 0;
      positive += s > 0;
      bothParticles += this->MemberOf(v) != 0 && s == 0;
      ++all;
    }
    if (negative && positive)
    {
      this->Across.push_back(c);
      this->CellSide.Set(c, 0);
    }
    else if (negative || positive)
    {
      this->CellSide.Set(c, negative ? -1 : 1);
    }
    else if (bothParticles == all)
    {
      // a cell all on the frontier goes to the side of its centroid
      double centroid[3] = { 0, 0, 0 };
      for (std::int64_t v : points)
      {
        for (int k = 0; k < 3; ++k)
        {
          centroid[k] += this->Mesh.Rest[3 * v + k] / all;
        }
      }
      const std::int64_t v = points[0];
      this->CellSide.Set(c,
        this->Bisector(centroid, this->FirstOf(v, this->InI), this->FirstOf(v, this->InJ)) <= 0.0
          ? -1
          : 1);
    }
  }
}

std::int64_t TearSession::IndexAcross(std::int64_t c) const
{
  const auto at = std::lower_bound(this->Across.begin(), this->Across.end(), c);
  return at != this->Across.end() && *at == c ? at - this->Across.begin() : -1;
}

std::vector<std::int64_t> TearSession::SplitCandidates()
{
  // the split of every cell across; crossings get temporary ids (-2, -3, ...)
  std::vector<std::array<double, 3>> temporaryPoint; // of id -2 - k at k
  auto temporaryCrossing = [&](std::int64_t a, std::int64_t b)
  {
    const auto found = this->CrossingIndex.emplace(
      std::make_pair(a, b), static_cast<std::int64_t>(this->CrossingIndex.size()));
    if (found.second)
    {
      temporaryPoint.push_back(this->CrossingPoint(a, b));
    }
    return -2 - found.first->second;
  };
  auto position = [&](std::int64_t id)
  { return id < 0 ? temporaryPoint[-2 - id].data() : &this->Mesh.Rest[3 * id]; };
  auto temporarySide = [&](std::int64_t v) { return v < 0 ? 0 : this->SideOf(v); };
  this->Pieces.assign(this->Across.size(), CellPieces());
  std::vector<std::int64_t> invalid;
  for (std::size_t k = 0; k < this->Across.size(); ++k)
  {
    if (!SplitCell(
          this->Mesh.Cells, this->Across[k], temporarySide, temporaryCrossing, this->Pieces[k]) ||
        !PiecesKeepOrientation(
          this->Mesh.Cells, this->Across[k], this->Pieces[k], this->Mesh.Rest.data(), position))
    {
      invalid.push_back(this->Across[k]);
    }
  }
  return invalid;
}

void TearSession::KeepWholeAround(std::vector<std::int64_t> invalid)
{
  // A cell that cannot be split keeps its faces and edges whole: so must the cells that
  // share a face or an edge of it from one side to the other.
  this->Valid.assign(this->Across.size(), 1);
  std::vector<std::int64_t> common;
  for (std::int64_t c : invalid)
  {
    this->Valid[this->IndexAcross(c)] = 0;
  }
  while (!invalid.empty())
  {
    const std::int64_t c = invalid.back();
    invalid.pop_back();
    for (std::int64_t f = this->Mesh.Cells.CellFaceOffsets[c];
         f < this->Mesh.Cells.CellFaceOffsets[c + 1];
         ++f)
    {
      const std::vector<std::int64_t> face = FacePoints(this->Mesh.Cells, f);
      std::vector<std::vector<std::int64_t>> shared;
      bool negative = false, positive = false;
      for (std::size_t k = 0; k < face.size(); ++k)
      {
        const std::int64_t a = face[k], b = face[(k + 1) % face.size()];
        negative = negative || this->SideOf(a) < 0;
        positive = positive || this->SideOf(a) > 0;
        if (this->SideOf(a) * this->SideOf(b) == -1)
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
        this->Mesh.CellsWithAll(points.data(), points.data() + points.size(), common);
        for (std::int64_t d : common)
        {
          const std::int64_t k = this->IndexAcross(d);
          if (k >= 0 && this->Valid[k])
          {
            this->Valid[k] = 0;
            invalid.push_back(d);
          }
        }
      }
    }
  }
}

void TearSession::FindCellsAcross()
{
  // The cells across the frontier and their split (Figure 6). Where a cell cannot be
  // split, the points of P_i's side next to P_j's move onto the frontier, once.
  for (int attempt = 0;; ++attempt)
  {
    this->SideCellsAround();
    this->KeepWholeAround(this->SplitCandidates());
    if (attempt == 1 || std::count(this->Valid.begin(), this->Valid.end(), 0) == 0)
    {
      break;
    }
    std::vector<std::int64_t> snapped; // points of P_i's side moved onto the frontier
    for (std::int64_t v : this->Side.Keys())
    {
      if (this->Side.Get(v) < 0)
      {
        for (std::int64_t n : this->Mesh.Neighbours(v))
        {
          if (this->SideOf(n) > 0)
          {
            snapped.push_back(v);
            break;
          }
        }
      }
    }
    for (std::int64_t v : snapped)
    {
      this->Side.Set(v, 0);
    }
  }
}

void TearSession::SplitCellsAcross()
{
  // The points inserted on the cut edges (Figure 4.2.b), on the plane between the
  // particles where it crosses the edge, kept off the edge's ends.
  std::map<std::int64_t, std::int64_t> realId; // temporary -> point
  std::vector<std::int64_t> used;              // the temporary ids of the pieces kept
  for (std::size_t k = 0; k < this->Across.size(); ++k)
  {
    if (!this->Valid[k])
    {
      continue;
    }
    for (const auto& face : this->Pieces[k].Negative)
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
  for (const auto& e : this->CrossingIndex)
  {
    const std::int64_t temporary = -2 - e.second;
    if (!std::binary_search(used.begin(), used.end(), temporary))
    {
      continue;
    }
    const std::int64_t a = e.first.first, b = e.first.second, id = this->Mesh.NumberOfPoints();
    this->Mesh.AppendPoint(this->CrossingPoint(a, b), -1, a);
    this->Mesh.Cells.NumberOfPoints++;
    this->Mesh.Stars.emplace_back();
    realId[temporary] = id;
    this->Ends[id] = { a, b };
    // (a region's ends by their whole index)
    this->Mesh.Inserted[id] = {
      this->Mesh.WholeIndex(a), this->Mesh.WholeIndex(b), this->CrossingParameter(a, b, true)
    };
    this->Side.Set(id, 0);
    ++this->Result.Inserted;
  }

  // Replace the split cells by their pieces.
  for (std::size_t k = 0; k < this->Across.size(); ++k)
  {
    const std::int64_t c = this->Across[k];
    if (!this->Valid[k])
    {
      continue;
    }
    ++this->Result.SplitCells;
    this->Result.SourceCells.push_back(this->Mesh.SourceCell[c]);
    this->Mesh.Alive[c] = 0;
    this->Mesh.ForgetNeighbours(c);
    this->CellSide.Set(c, 0); // split: on neither side
    for (std::int64_t v : this->Mesh.Cells.CellPoints(c))
    {
      auto& star = this->Mesh.Stars[v];
      star.erase(std::find(star.begin(), star.end(), c));
    }
    const std::int64_t firstFace = this->Mesh.Cells.CellFaceOffsets[c];
    for (int s = 0; s < 2; ++s)
    {
      auto& faces = s == 0 ? this->Pieces[k].Negative : this->Pieces[k].Positive;
      const auto& parents =
        s == 0 ? this->Pieces[k].NegativeParent : this->Pieces[k].PositiveParent;
      const auto piece = static_cast<std::int64_t>(this->Mesh.Cells.NumberOfCells());
      for (std::size_t f = 0; f < faces.size(); ++f)
      {
        for (std::int64_t& id : faces[f])
        {
          id = id < 0 ? realId.at(id) : id;
        }
        this->Mesh.Cells.FacePoints.insert(
          this->Mesh.Cells.FacePoints.end(), faces[f].begin(), faces[f].end());
        this->Mesh.Cells.FaceOffsets.push_back(
          static_cast<std::int64_t>(this->Mesh.Cells.FacePoints.size()));
        this->Mesh.FaceCrack.push_back(
          parents[f] < 0 ? 0 : this->Mesh.FaceCrack[firstFace + parents[f]]);
      }
      this->Mesh.Cells.CellFaceOffsets.push_back(
        static_cast<std::int64_t>(this->Mesh.Cells.FaceOffsets.size() - 1));
      this->Mesh.Alive.push_back(1);
      this->Mesh.SourceCell.push_back(this->Mesh.SourceCell[c]);
      for (std::int64_t v : this->Mesh.Cells.CellPoints(static_cast<std::size_t>(piece)))
      {
        this->Mesh.Stars[v].push_back(piece);
      }
      this->Mesh.ForgetNeighbours(piece);
      this->CellSide.Set(piece, s == 0 ? -1 : 1);
    }
  }
  for (std::size_t k = 0; k < this->Across.size(); ++k)
  {
    if (!this->Valid[k])
    {
      this->CellSide.Set(this->Across[k], 0); // the tip of the tear: not cut
    }
  }
}
} // namespace mgm
