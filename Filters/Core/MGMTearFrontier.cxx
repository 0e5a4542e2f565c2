// SPDX-License-Identifier: GPL-3.0-or-later
// The frontier between two influence areas (paper 4.3, Figures 4 and 5): the areas, the
// classification (well-defined through shared points or between points, ill-defined), the
// local remap and growth that make an ill-defined frontier well-defined, and the points
// the plane between the particles passes through.
#include "MGMTearSession.h"

#include <algorithm>

namespace mgm
{
TearSession::TearSession(TearingMesh& mesh,
  const std::vector<std::int64_t>& groupI,
  const std::vector<std::int64_t>& groupJ,
  const double* restParticles)
  : Mesh(mesh)
  , RestParticles(restParticles)
  , InI(groupI.begin(), groupI.end())
  , InJ(groupJ.begin(), groupJ.end())
  , FirstNew(static_cast<std::int64_t>(mesh.NumberOfPoints()))
  , Member(mesh.MemberTable)
  , Side(mesh.SideTable)
  , CellSide(mesh.CellSideTable)
{
}

std::int64_t TearSession::FirstOf(std::int64_t v, const std::set<std::int64_t>& group) const
{
  const int w = this->Mesh.Width;
  for (int k = 0; k < w; ++k)
  {
    if (group.count(this->Mesh.Ids[v * w + k]))
    {
      return this->Mesh.Ids[v * w + k];
    }
  }
  return *group.begin();
}

double TearSession::Bisector(const double* x, std::int64_t i, std::int64_t j) const
{
  const double* r = this->RestParticles;
  double di = 0, dj = 0;
  for (int k = 0; k < 3; ++k)
  {
    di += (x[k] - r[3 * i + k]) * (x[k] - r[3 * i + k]);
    dj += (x[k] - r[3 * j + k]) * (x[k] - r[3 * j + k]);
  }
  return di - dj;
}

double TearSession::CrossingParameter(std::int64_t a, std::int64_t b, bool clamp) const
{
  const std::int64_t i = this->FirstOf(a, this->InI), j = this->FirstOf(b, this->InJ);
  const double fa = this->Bisector(&this->Mesh.Rest[3 * a], i, j);
  const double fb = this->Bisector(&this->Mesh.Rest[3 * b], i, j);
  const double t = fa <= 0.0 && fb >= 0.0 && fa < fb ? fa / (fa - fb) : 0.5;
  return clamp ? std::min(0.9, std::max(0.1, t)) : t;
}

std::array<double, 3> TearSession::CrossingPoint(std::int64_t a, std::int64_t b) const
{
  const double t = this->CrossingParameter(a, b, true);
  std::array<double, 3> x;
  for (int k = 0; k < 3; ++k)
  {
    x[k] = (1 - t) * this->Mesh.Rest[3 * a + k] + t * this->Mesh.Rest[3 * b + k];
  }
  return x;
}

bool TearSession::Touching()
{
  for (std::int64_t v : this->Side.Keys())
  {
    if (this->Side.Get(v) == -1)
    {
      for (std::int64_t n : this->Mesh.Neighbours(v))
      {
        if (this->Side.Get(n) == 1)
        {
          return true;
        }
      }
    }
  }
  return false;
}

bool TearSession::FindAreas(const std::vector<std::int64_t>& groupI,
  const std::vector<std::int64_t>& groupJ)
{
  const auto numberOfParticles = static_cast<std::int64_t>(this->Mesh.Areas.size());
  for (std::int64_t p : groupI)
  {
    if (p < 0 || p >= numberOfParticles || this->InJ.count(p))
    {
      return false;
    }
  }
  for (std::int64_t p : groupJ)
  {
    if (p < 0 || p >= numberOfParticles)
    {
      return false;
    }
  }
  // The two influence areas: bit 1 for G_i, bit 2 for G_j.
  std::vector<IndexMap::Entry> bits;
  for (int g = 0; g < 2; ++g)
  {
    for (std::int64_t p : g == 0 ? groupI : groupJ)
    {
      for (std::int64_t v : this->Mesh.AreaOf(p))
      {
        bits.emplace_back(v, 1 << g);
      }
    }
  }
  this->Member.Merge(OrById(std::move(bits)));
  bool hasI = false, hasJ = false;
  for (std::int64_t v : this->Member.Keys())
  {
    hasI = hasI || (this->Member.Get(v) & 1);
    hasJ = hasJ || (this->Member.Get(v) & 2);
  }
  return hasI && hasJ;
}

bool TearSession::FindSides()
{
  // Classify the frontier (paper 4.3).
  bool shared = false, onlyI = false, onlyJ = false;
  for (std::int64_t v : this->Member.Keys())
  {
    const int m = this->Member.Get(v);
    shared = shared || m == 3;
    onlyI = onlyI || m == 1;
    onlyJ = onlyJ || m == 2;
  }
  bool wellDefined = onlyI && onlyJ;
  const auto& members = this->Member.Keys();
  for (auto v = members.begin(); wellDefined && v != members.end(); ++v)
  {
    if (shared && this->Member.Get(*v) == 3)
    {
      // thin: every shared point is next to both exclusive parts (a single path, 4.1.a)
      int next = 0;
      for (std::int64_t n : this->Mesh.Neighbours(*v))
      {
        const int b = this->MemberOf(n);
        next |= b == 1 ? 1 : b == 2 ? 2 : 0;
      }
      wellDefined = next == 3;
    }
  }
  for (std::int64_t v : this->Member.Keys())
  {
    const int m = this->Member.Get(v);
    this->Side.Set(v, m == 1 ? -1 : m == 2 ? 1 : 0);
  }
  this->Result.Type = shared ? Frontier::Shared : Frontier::Touching;
  if (wellDefined && !shared && !this->Touching())
  {
    wellDefined = false;
  }
  if (wellDefined)
  {
    return true;
  }
  // the local remap (Figure 5): each point of G_i n G_j to the nearer of its particles
  for (std::int64_t v : this->Side.Keys())
  {
    const int m = this->MemberOf(v);
    this->Side.Set(v,
      m == 1   ? -1
      : m == 2 ? 1
      : this->Bisector(
          &this->Mesh.Rest[3 * v], this->FirstOf(v, this->InI), this->FirstOf(v, this->InJ)) <= 0.0
        ? -1
        : 1);
  }
  // Areas that do not meet (Figure 5.2: other particles' points between them) grow by
  // a local flood, ring by ring through the mesh edges, until the two fronts meet; a
  // point takes the side it is reached from, the nearer particle's when both reach it
  // in one ring. No meeting within as many points as the areas hold: refused.
  std::vector<std::int64_t> front = this->Side.Keys();
  const std::size_t limit = front.size();
  std::size_t grown = 0;
  bool met = this->Touching();
  std::vector<IndexMap::Entry> reached, ring;
  while (!met && !front.empty() && grown <= limit)
  {
    reached.clear();
    for (std::int64_t v : front)
    {
      for (std::int64_t n : this->Mesh.Neighbours(v))
      {
        if (!this->Side.Has(n))
        {
          reached.emplace_back(n, this->Side.Get(v) < 0 ? 1 : 2);
        }
      }
    }
    ring = OrById(std::move(reached));
    reached.clear();
    front.clear();
    for (auto& r : ring)
    {
      const bool nearerI =
        this->Bisector(&this->Mesh.Rest[3 * r.first], *this->InI.begin(), *this->InJ.begin()) <= 0;
      r.second = r.second == 1 || (r.second == 3 && nearerI) ? -1 : 1;
      front.push_back(r.first);
    }
    this->Side.Merge(ring);
    grown += ring.size();
    // only the new points can make the two sides meet
    for (std::size_t k = 0; k < ring.size() && !met; ++k)
    {
      for (std::int64_t n : this->Mesh.Neighbours(ring[k].first))
      {
        met = met || this->Side.Get(n) == -ring[k].second;
      }
    }
  }
  this->Result.Type = met ? Frontier::Remapped : Frontier::IllDefined;
  return met;
}

const std::vector<std::int64_t>& TearSession::CellsAround()
{
  // found once: from the frontier's classification to the split, the points that have a
  // side stay the same (some move onto the frontier) and so do the cells around them
  std::vector<std::int64_t>& cells = this->RegionCells;
  if (!cells.empty())
  {
    return cells;
  }
  // each cell once: a mark per cell, reset after
  auto& marks = this->Mesh.CellMarks;
  marks.resize(this->Mesh.Cells.NumberOfCells(), 0);
  for (std::int64_t v : this->Side.Keys())
  {
    for (std::int64_t c : this->Mesh.StarOf(v))
    {
      if (!marks[c])
      {
        marks[c] = 1;
        cells.push_back(c);
      }
    }
  }
  for (std::int64_t c : cells)
  {
    marks[c] = 0;
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

void TearSession::MovePointsOnThePlane()
{
  // A point that the plane between the particles passes (almost) through is on the
  // frontier: the separation goes through it (Figure 6.2), not through a sliver beside it.
  // The edges from P_i's side to P_j's, found in the cells that hold both sides.
  const VolumeCells& cells = this->Mesh.Cells;
  std::vector<std::int64_t> onPlane;
  for (std::int64_t c : this->CellsAround())
  {
    const std::int64_t* ids = cells.FacePoints.data();
    const std::int64_t first = cells.FaceOffsets[cells.CellFaceOffsets[c]];
    const std::int64_t last = cells.FaceOffsets[cells.CellFaceOffsets[c + 1]];
    bool negative = false, positive = false;
    for (std::int64_t k = first; k < last; ++k)
    {
      negative = negative || this->SideOf(ids[k]) < 0;
      positive = positive || this->SideOf(ids[k]) > 0;
    }
    if (!negative || !positive)
    {
      continue;
    }
    for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
    {
      const std::int64_t b = cells.FaceOffsets[f], n = cells.FaceOffsets[f + 1] - b;
      for (std::int64_t k = 0; k < n; ++k)
      {
        std::int64_t a = ids[b + k], z = ids[b + (k + 1) % n];
        if (this->SideOf(a) * this->SideOf(z) != -1)
        {
          continue;
        }
        if (this->SideOf(a) > 0)
        {
          std::swap(a, z);
        }
        const double t = this->CrossingParameter(a, z, false);
        if (t < 0.1)
        {
          onPlane.push_back(a);
        }
        if (t > 0.9)
        {
          onPlane.push_back(z);
        }
      }
    }
  }
  for (std::int64_t v : onPlane)
  {
    this->Side.Set(v, 0);
  }
}
} // namespace mgm
