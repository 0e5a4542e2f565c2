// SPDX-License-Identifier: GPL-3.0-or-later
// The separation (paper 4.3): the faces between the two sides, all of whose points are on
// the frontier, become cracks and are unsewn (Figure 4.1, MGMUnsew); each side keeps only
// its own particles, new points those of the edge end on their side; and every particle
// of the frontier keeps only the part of its area still connected to it (the local
// re-flood that cannot cross the cut).
#include "MGMTearSession.h"

#include "MGMGeometry.h"

#include <algorithm>

namespace mgm
{
namespace
{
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
} // namespace

bool TearSession::Unsew()
{
  // The faces between the two sides, all of whose points are on the frontier (Figure 4.1).
  std::vector<std::int64_t> marked, across;
  for (std::int64_t c : this->CellSide.Keys())
  {
    const int side = this->CellSide.Get(c);
    if (side == 0)
    {
      continue;
    }
    for (std::int64_t f = this->Mesh.Cells.CellFaceOffsets[c];
         f < this->Mesh.Cells.CellFaceOffsets[c + 1];
         ++f)
    {
      const auto* begin = &this->Mesh.Cells.FacePoints[this->Mesh.Cells.FaceOffsets[f]];
      const auto* end =
        begin + (this->Mesh.Cells.FaceOffsets[f + 1] - this->Mesh.Cells.FaceOffsets[f]);
      if (std::any_of(begin, end, [&](std::int64_t v) { return this->SideOf(v) != 0; }))
      {
        continue;
      }
      const auto key = FaceKey(this->Mesh.Cells, f);
      this->Mesh.CellsWithAll(begin, end, across);
      for (std::int64_t d : across)
      {
        if (d == c || this->CellSide.Get(d) != -side)
        {
          continue;
        }
        const std::int64_t g = FaceOfCell(this->Mesh.Cells, d, key);
        if (g >= 0)
        {
          if (!this->Mesh.FaceCrack[f] && !this->Mesh.FaceCrack[g])
          {
            this->Cracks.push_back({ f, g, c, d });
          }
          this->Mesh.FaceCrack[f] = this->Mesh.FaceCrack[g] = 1;
          marked.push_back(f);
          this->Result.SourceCells.push_back(this->Mesh.SourceCell[c]);
        }
      }
    }
  }
  this->KeepSmallPiecesAttached();
  for (std::int64_t f : marked)
  {
    if (this->Mesh.FaceCrack[f]) // (not kept sewn to a small piece)
    {
      this->FrontierPoints.insert(this->FrontierPoints.end(),
        this->Mesh.Cells.FacePoints.begin() + this->Mesh.Cells.FaceOffsets[f],
        this->Mesh.Cells.FacePoints.begin() + this->Mesh.Cells.FaceOffsets[f + 1]);
    }
  }
  std::sort(this->FrontierPoints.begin(), this->FrontierPoints.end());
  this->FrontierPoints.erase(std::unique(this->FrontierPoints.begin(), this->FrontierPoints.end()),
    this->FrontierPoints.end());
  this->Result.FrontierPoints = this->FrontierPoints.size();

  // Unsew them; the copies keep their source's rest position and particles.
  for (std::int64_t v : this->FrontierPoints)
  {
    for (std::int64_t c : this->Mesh.StarOf(v))
    {
      this->Mesh.ForgetNeighbours(c); // their points may change
    }
  }
  const auto copies =
    UnsewAround(this->Mesh.Cells, this->Mesh.Stars, this->Mesh.FaceCrack, this->FrontierPoints);
  for (const auto& copy : copies)
  {
    const std::int64_t v = copy.second;
    this->Mesh.AppendPoint(
      { this->Mesh.Rest[3 * v], this->Mesh.Rest[3 * v + 1], this->Mesh.Rest[3 * v + 2] },
      this->Mesh.SourcePoint[v],
      v);
    if (this->Ends.count(v))
    {
      this->Ends[copy.first] = this->Ends[v];
    }
    const auto inserted = this->Mesh.Inserted.find(v);
    if (inserted != this->Mesh.Inserted.end())
    {
      this->Mesh.Inserted[copy.first] = inserted->second;
    }
    this->Side.Set(copy.first, 0);
  }
  this->Result.Duplicated = copies.size();
  this->Result.Copies = copies;
  return !this->FrontierPoints.empty(); // else nothing separates the two sides here
}

void TearSession::KeepSmallPiecesAttached()
{
  // The pieces the new cracks would cut off, through the faces not cracked: one smaller
  // than a quarter of its side's cells in the region, and inside the cells around the
  // areas (else it joins the rest of the mesh), is a sliver that no particle holds (a part
  // of an area that meets the rest of it through edges or points only), not a piece: its
  // new cracks are not cut and it stays with the other side.
  const VolumeCells& cells = this->Mesh.Cells;
  std::size_t count[2] = { 0, 0 };
  for (std::int64_t c : this->CellSide.Keys())
  {
    const int side = this->CellSide.Get(c);
    count[0] += side < 0;
    count[1] += side > 0;
  }
  IndexMap piece(this->Mesh.PieceTable); // cell -> its piece
  std::vector<std::vector<std::int64_t>> members;
  std::vector<char> small;
  std::vector<std::int64_t> points, across;
  for (const NewCrack& crack : this->Cracks)
  {
    for (std::int64_t seed : { crack.C, crack.D })
    {
      if (piece.Has(seed))
      {
        continue;
      }
      const std::size_t budget = count[this->CellSide.Get(seed) > 0] / 4;
      const int index = static_cast<int>(members.size());
      std::vector<std::int64_t> list{ seed };
      piece.Set(seed, index);
      bool large = list.size() > budget;
      for (std::size_t next = 0; next < list.size() && !large; ++next)
      {
        const std::int64_t x = list[next];
        for (std::int64_t f = cells.CellFaceOffsets[x]; f < cells.CellFaceOffsets[x + 1] && !large;
             ++f)
        {
          if (this->Mesh.FaceCrack[f])
          {
            continue;
          }
          this->Mesh.CellsWithAll(cells.FacePoints.data() + cells.FaceOffsets[f],
            cells.FacePoints.data() + cells.FaceOffsets[f + 1],
            across);
          for (std::int64_t y : across)
          {
            if (y == x)
            {
              continue;
            }
            if (!this->CellSide.Has(y))
            {
              // beyond the cells around the areas: joined to the rest of the mesh
              large = true;
              continue;
            }
            if (piece.Has(y))
            {
              // reached before: by this piece, or by a large one that stopped early
              large = large || piece.Get(y) != index;
              continue;
            }
            piece.Set(y, index);
            list.push_back(y);
            large = large || list.size() > budget;
          }
        }
      }
      members.push_back(std::move(list));
      small.push_back(!large);
    }
  }
  for (std::size_t k = 0; k < members.size(); ++k)
  {
    if (!small[k])
    {
      continue;
    }
    const int side = this->CellSide.Get(members[k].front());
    for (const NewCrack& crack : this->Cracks)
    {
      if ((piece.Has(crack.C) && piece.Get(crack.C) == static_cast<int>(k)) ||
          (piece.Has(crack.D) && piece.Get(crack.D) == static_cast<int>(k)))
      {
        this->Mesh.FaceCrack[crack.F] = this->Mesh.FaceCrack[crack.G] = 0;
      }
    }
    // its cells and points go to the other side; its points take that side's particles
    for (std::int64_t c : members[k])
    {
      if (this->CellSide.Get(c) == side)
      {
        this->CellSide.Set(c, -side);
      }
      cells.CellPoints(static_cast<std::size_t>(c), points);
      for (std::int64_t v : points)
      {
        if (this->Side.Has(v) && this->Side.Get(v) == side)
        {
          this->Side.Set(v, -side);
          this->Reattached.push_back(v);
        }
      }
    }
  }
  std::sort(this->Reattached.begin(), this->Reattached.end());
  this->Reattached.erase(
    std::unique(this->Reattached.begin(), this->Reattached.end()), this->Reattached.end());
}

void TearSession::TakeNeighboursParticles()
{
  // a point of a piece kept attached takes the particles of a neighbour on its new side,
  // front by front from the points that have them
  const auto w = static_cast<std::size_t>(this->Mesh.Width);
  std::vector<std::int64_t> waiting = this->Reattached;
  std::vector<char> done(waiting.size(), 0);
  auto isWaiting = [&](std::int64_t v)
  {
    const auto at = std::lower_bound(waiting.begin(), waiting.end(), v);
    return at != waiting.end() && *at == v && !done[at - waiting.begin()];
  };
  for (bool progress = true; progress;)
  {
    progress = false;
    std::vector<std::pair<std::size_t, std::int64_t>> taken; // (waiting index, from)
    for (std::size_t k = 0; k < waiting.size(); ++k)
    {
      if (done[k])
      {
        continue;
      }
      for (std::int64_t n : this->Mesh.Neighbours(waiting[k]))
      {
        if (!isWaiting(n) && this->SideOf(n) == this->SideOf(waiting[k]) &&
            this->Mesh.Ids[n * w] >= 0)
        {
          taken.emplace_back(k, n);
          break;
        }
      }
    }
    for (const auto& t : taken)
    {
      const std::int64_t v = waiting[t.first];
      const std::vector<std::int64_t> ids(
        this->Mesh.Ids.begin() + t.second * w, this->Mesh.Ids.begin() + (t.second + 1) * w);
      const std::vector<double> weights(
        this->Mesh.Weights.begin() + t.second * w, this->Mesh.Weights.begin() + (t.second + 1) * w);
      this->Mesh.SetParticles(v, ids.data(), weights.data());
      this->Mesh.Changed[v] = 1;
      this->Result.ChangedPoints.push_back(v);
      done[t.first] = 1;
      progress = true;
    }
  }
}

namespace
{
/// How many particles drive point v of the mesh.
std::size_t ParticleCount(const TearingMesh& mesh, std::int64_t v)
{
  const std::int64_t* ids = &mesh.Ids[v * mesh.Width];
  return static_cast<std::size_t>(
    std::count_if(ids, ids + mesh.Width, [](std::int64_t p) { return p >= 0; }));
}
} // namespace

std::map<std::int64_t, int> TearSession::CountParticles()
{
  const auto w = static_cast<std::size_t>(this->Mesh.Width);
  auto count = [&](std::int64_t v) { return static_cast<int>(ParticleCount(this->Mesh, v)); };
  std::set<std::int64_t> particles(this->InI);
  particles.insert(this->InJ.begin(), this->InJ.end());
  std::map<std::int64_t, int> before;
  for (std::int64_t v : this->Side.Keys())
  {
    before[v] = count(v);
    for (std::size_t k = 0; k < w && this->Mesh.Ids[v * w + k] >= 0; ++k)
    {
      particles.insert(this->Mesh.Ids[v * w + k]);
    }
  }
  for (std::int64_t p : particles)
  {
    for (std::int64_t v : this->Mesh.AreaOf(p))
    {
      before.emplace(v, count(v));
    }
  }
  return before;
}

void TearSession::RefillParticles(const std::map<std::int64_t, int>& before)
{
  // One relaxation of the flood through the edges, which no longer cross the cut: a
  // neighbour's particle q reaches v at the neighbour's weight plus the edge's length.
  const auto w = static_cast<std::size_t>(this->Mesh.Width);
  auto count = [&](std::int64_t v) { return ParticleCount(this->Mesh, v); };
  std::vector<std::pair<double, std::int64_t>> list; // (weight, particle), reused
  for (int pass = 0; pass < 3; ++pass)
  {
    bool any = false;
    for (std::int64_t v : this->Result.ChangedPoints)
    {
      std::size_t target = 0;
      const auto known = before.find(v);
      if (known != before.end())
      {
        target = static_cast<std::size_t>(known->second);
      }
      else
      {
        for (std::int64_t n : this->Mesh.Neighbours(v))
          target = std::max(target, count(n));
      }
      const std::size_t have = count(v);
      if (have >= target)
      {
        continue;
      }
      list.clear();
      for (std::size_t k = 0; k < have; ++k)
      {
        list.emplace_back(this->Mesh.Weights[v * w + k], this->Mesh.Ids[v * w + k]);
      }
      const auto own = list.size();
      for (std::int64_t n : this->Mesh.Neighbours(v))
      {
        const double edge = Distance(&this->Mesh.Rest[3 * v], &this->Mesh.Rest[3 * n]);
        for (std::size_t k = 0; k < w && this->Mesh.Ids[n * w + k] >= 0; ++k)
        {
          const std::int64_t q = this->Mesh.Ids[n * w + k];
          if (std::none_of(list.begin(),
                list.begin() + own,
                [q](const std::pair<double, std::int64_t>& e) { return e.second == q; }))
          {
            list.emplace_back(this->Mesh.Weights[n * w + k] + edge, q);
          }
        }
      }
      // the nearest of each new particle, then the nearest new ones up to the target
      std::sort(list.begin() + own, list.end());
      std::vector<std::pair<double, std::int64_t>> taken(list.begin(), list.begin() + own);
      for (auto e = list.begin() + own; e != list.end() && taken.size() < target; ++e)
      {
        if (std::none_of(taken.begin(),
              taken.end(),
              [&](const std::pair<double, std::int64_t>& t) { return t.second == e->second; }))
        {
          taken.push_back(*e);
        }
      }
      if (taken.size() == own)
      {
        continue; // no neighbour has more
      }
      std::sort(taken.begin(), taken.end());
      std::vector<std::int64_t> ids(w, -1);
      std::vector<double> weights(w, 0.0);
      for (std::size_t k = 0; k < taken.size(); ++k)
      {
        weights[k] = taken[k].first;
        ids[k] = taken[k].second;
      }
      this->Mesh.SetParticles(v, ids.data(), weights.data());
      this->Mesh.Changed[v] = 1;
      any = true;
    }
    if (!any)
    {
      break;
    }
  }
}

void TearSession::SeparateParticles()
{
  // Each side keeps its own particle (the local re-flood that cannot cross the cut).
  const auto width = static_cast<std::size_t>(this->Mesh.Width);
  const std::map<std::int64_t, int> before = this->CountParticles();
  std::map<std::int64_t, std::vector<std::int64_t>> endIds;
  std::map<std::int64_t, std::vector<double>> endWeights;
  for (const auto& e : this->Ends)
  {
    for (std::int64_t v : { e.second.first, e.second.second })
    {
      endIds[v].assign(
        this->Mesh.Ids.begin() + v * width, this->Mesh.Ids.begin() + (v + 1) * width);
      endWeights[v].assign(
        this->Mesh.Weights.begin() + v * width, this->Mesh.Weights.begin() + (v + 1) * width);
    }
  }
  std::vector<std::int64_t> ids;
  std::vector<double> weights; // a point's, reused from point to point
  for (std::int64_t v : this->Side.Keys())
  {
    int where = this->Side.Get(v);
    if (where == 0)
    {
      bool negative = false, positive = false;
      for (std::int64_t c : this->Mesh.StarOf(v))
      {
        negative = negative || this->CellSide.Get(c) < 0;
        positive = positive || this->CellSide.Get(c) > 0;
      }
      where = negative == positive ? 0 : negative ? -1 : 1;
    }
    ids.assign(this->Mesh.Ids.begin() + v * width, this->Mesh.Ids.begin() + (v + 1) * width);
    weights.assign(
      this->Mesh.Weights.begin() + v * width, this->Mesh.Weights.begin() + (v + 1) * width);
    const auto end = this->Ends.find(v);
    if (end != this->Ends.end() && where > 0)
    {
      ids = endIds[end->second.second];
      weights = endWeights[end->second.second];
    }
    const std::set<std::int64_t>& own = where < 0 ? this->InI : this->InJ;
    const std::set<std::int64_t>& other = where < 0 ? this->InJ : this->InI;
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
      !std::equal(ids.begin(), ids.end(), this->Mesh.Ids.begin() + v * width) ||
      !std::equal(weights.begin(), weights.end(), this->Mesh.Weights.begin() + v * width);
    if (differs)
    {
      this->Mesh.SetParticles(v, ids.data(), weights.data());
      this->Mesh.Changed[v] = 1;
    }
    if (differs || v >= this->FirstNew)
    {
      this->Result.ChangedPoints.push_back(v);
    }
  }
  this->TakeNeighboursParticles();
  // No particle reaches across the cut: every particle of the frontier keeps the part of
  // its area connected to it (the local re-flood); points left without a particle take
  // one from a neighbour on their side.
  std::set<std::int64_t> involved(this->InI);
  involved.insert(this->InJ.begin(), this->InJ.end());
  for (std::int64_t v : this->Side.Keys())
  {
    for (std::size_t k = 0; k < width; ++k)
    {
      if (this->Mesh.Ids[v * width + k] >= 0)
      {
        involved.insert(this->Mesh.Ids[v * width + k]);
      }
    }
  }
  for (std::int64_t p : involved)
  {
    this->Mesh.Reflood(p, this->RestParticles, this->Result.ChangedPoints);
  }
  std::sort(this->Result.ChangedPoints.begin(), this->Result.ChangedPoints.end());
  this->Result.ChangedPoints.erase(
    std::unique(this->Result.ChangedPoints.begin(), this->Result.ChangedPoints.end()),
    this->Result.ChangedPoints.end());
  this->RefillParticles(before);
  std::sort(this->Result.SourceCells.begin(), this->Result.SourceCells.end());
  this->Result.SourceCells.erase(
    std::unique(this->Result.SourceCells.begin(), this->Result.SourceCells.end()),
    this->Result.SourceCells.end());
}

void TearingMesh::Reflood(std::int64_t p,
  const double* restParticles,
  std::vector<std::int64_t>& changed)
{
  std::vector<std::int64_t> area = this->AreaOf(p);
  if (area.size() < 2)
  {
    return;
  }
  // in ascending order: the result depends on the points, not on the order the tears
  // gave the area (a region cut out of the mesh lists it so too); from the point of the
  // area nearest to the particle (the first of equals), through the area only
  std::sort(area.begin(), area.end());
  std::int64_t seed = area.front();
  for (std::int64_t v : area)
  {
    if (Distance(&this->Rest[3 * v], restParticles + 3 * p) <
        Distance(&this->Rest[3 * seed], restParticles + 3 * p))
    {
      seed = v;
    }
  }
  // marks: 1 in the area, 2 reached (reset before leaving)
  this->Marks.resize(this->NumberOfPoints(), 0);
  for (std::int64_t v : area)
  {
    this->Marks[v] = 1;
  }
  this->Marks[seed] = 2;
  std::size_t reached = 1;
  std::vector<std::int64_t> front{ seed };
  while (!front.empty())
  {
    const std::int64_t v = front.back();
    front.pop_back();
    for (std::int64_t n : this->Neighbours(v))
    {
      if (this->Marks[n] == 1)
      {
        this->Marks[n] = 2;
        ++reached;
        front.push_back(n);
      }
    }
  }
  std::vector<std::int64_t> cutOff;
  for (std::int64_t v : area)
  {
    if (this->Marks[v] != 2)
    {
      cutOff.push_back(v);
    }
    this->Marks[v] = 0;
  }
  if (reached == area.size())
  {
    return;
  }
  const auto w = static_cast<std::size_t>(this->Width);
  std::vector<std::int64_t> orphans;
  for (std::int64_t v : cutOff)
  {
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
} // namespace mgm
