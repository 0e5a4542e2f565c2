// SPDX-License-Identifier: GPL-3.0-or-later
// The events of paper 4.3: which particle pairs neighbour each other, elongation and
// compression of the pairs or of the mesh edges, their order, and the plan that turns the
// events of a step into tears (one cut across a whole frontier where the torn pairs
// separate two pieces of particles).
#include "MGMTear.h"

#include "MGMGeometry.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

namespace mgm
{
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
  std::size_t& skipped,
  EventMargins* margins)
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
    const double ratio = Distance(current + 3 * p.A, current + 3 * p.B) / p.RestLength;
    if (margins)
    {
      margins->Add(ratio, elongation, compression);
    }
    if (Measure(ratio, elongation, compression, false, event))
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
  std::vector<TearEvent>& events,
  EventMargins* margins)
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
      if (!(rest > 0.0))
      {
        return;
      }
      const double ratio = Distance(current + 3 * u, current + 3 * v) / rest;
      if (margins)
      {
        margins->Add(ratio, elongation, compression);
      }
      if (!Measure(ratio, elongation, compression, true, event))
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
std::vector<std::int64_t> PiecesOf(const std::vector<ParticlePair>& pairs, std::size_t n)
{
  std::vector<std::int64_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const ParticlePair& p : pairs)
  {
    const std::int64_t a = FindRoot(parent, p.A), b = FindRoot(parent, p.B);
    parent[std::max(a, b)] = std::min(a, b);
  }
  for (std::size_t p = 0; p < n; ++p)
  {
    parent[p] = FindRoot(parent, static_cast<std::int64_t>(p));
  }
  return parent;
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
