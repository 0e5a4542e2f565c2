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
  for (const auto& s : this->Side)
  {
    if (s.second == -1)
    {
      for (std::int64_t n : this->Mesh.Neighbours(s.first))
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
  std::vector<PointMap::Entry> bits;
  for (int g = 0; g < 2; ++g)
  {
    for (std::int64_t p : g == 0 ? groupI : groupJ)
    {
      for (std::int64_t v : this->Mesh.Areas[p])
      {
        bits.emplace_back(v, 1 << g);
      }
    }
  }
  this->Member = PointMap::OrOf(std::move(bits));
  bool hasI = false, hasJ = false;
  for (const auto& m : this->Member)
  {
    hasI = hasI || (m.second & 1);
    hasJ = hasJ || (m.second & 2);
  }
  return hasI && hasJ;
}

bool TearSession::FindSides()
{
  // Classify the frontier (paper 4.3).
  bool shared = false, onlyI = false, onlyJ = false;
  for (const auto& m : this->Member)
  {
    shared = shared || m.second == 3;
    onlyI = onlyI || m.second == 1;
    onlyJ = onlyJ || m.second == 2;
  }
  bool wellDefined = onlyI && onlyJ;
  for (auto m = this->Member.begin(); wellDefined && m != this->Member.end(); ++m)
  {
    if (shared && m->second == 3)
    {
      // thin: every shared point is next to both exclusive parts (a single path, 4.1.a)
      int next = 0;
      for (std::int64_t n : this->Mesh.Neighbours(m->first))
      {
        const int b = this->MemberOf(n);
        next |= b == 1 ? 1 : b == 2 ? 2 : 0;
      }
      wellDefined = next == 3;
    }
  }
  for (const auto& m : this->Member)
  {
    this->Side[m.first] = m.second == 1 ? -1 : m.second == 2 ? 1 : 0;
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
  for (auto& s : this->Side)
  {
    const int m = this->MemberOf(s.first);
    s.second = m == 1   ? -1
               : m == 2 ? 1
               : this->Bisector(&this->Mesh.Rest[3 * s.first],
                   this->FirstOf(s.first, this->InI),
                   this->FirstOf(s.first, this->InJ)) <= 0.0
                 ? -1
                 : 1;
  }
  // Areas that do not meet (Figure 5.2: other particles' points between them) grow by
  // a local flood, ring by ring through the mesh edges, until the two fronts meet; a
  // point takes the side it is reached from, the nearer particle's when both reach it
  // in one ring. No meeting within as many points as the areas hold: refused.
  std::vector<std::int64_t> front;
  for (const auto& s : this->Side)
  {
    front.push_back(s.first);
  }
  const std::size_t limit = front.size();
  std::size_t grown = 0;
  bool met = this->Touching();
  std::vector<PointMap::Entry> reached, ring;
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
    const PointMap next = PointMap::OrOf(std::move(reached));
    ring.assign(next.begin(), next.end());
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

void TearSession::MovePointsOnThePlane()
{
  // A point that the plane between the particles passes (almost) through is on the
  // frontier: the separation goes through it (Figure 6.2), not through a sliver beside it.
  std::vector<std::int64_t> onPlane;
  for (const auto& s : this->Side)
  {
    if (s.second == 0)
    {
      continue;
    }
    for (std::int64_t n : this->Mesh.Neighbours(s.first))
    {
      if (this->SideOf(n) == -s.second)
      {
        const std::int64_t a = s.second < 0 ? s.first : n, b = s.second < 0 ? n : s.first;
        const double t = this->CrossingParameter(a, b, false);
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
    this->Side[v] = 0;
  }
}
} // namespace mgm
