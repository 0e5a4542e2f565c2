// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMMassNetworks.h"

#include "MGMError.h"
#include "MGMGeometry.h"
#include "MGMValidation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace mgm
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double LinkBytes = sizeof(MassLink) + 16.0; // a link and its pair of masses
using Pairs = std::vector<std::pair<std::int64_t, std::int64_t>>;

/// Each pair once, ascending.
void SortUnique(Pairs& pairs)
{
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

/// The links of the pairs (ascending, each once), in that order.
void AddLinks(Pairs& pairs, const MassLink& prototype, MassNetwork& network)
{
  SortUnique(pairs);
  network.Links.reserve(network.Links.size() + pairs.size());
  for (const auto& p : pairs)
  {
    MassLink link = prototype;
    link.A = p.first;
    link.B = p.second;
    network.Links.push_back(link);
  }
}
} // namespace

double LatticePointCount(const double box[6], double h)
{
  double cells = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    cells *= std::floor(std::max(0.0, box[2 * a + 1] - box[2 * a]) / h + 1e-9) + 1.0;
  }
  return cells;
}

void BuildLatticeNetwork(const double box[6],
  double h,
  const InsideTest& inside,
  const MassLink& prototype,
  double mass,
  MassNetwork& network)
{
  // before any allocation: the index table, the masses and up to 13 links per mass
  const double cells = LatticePointCount(box, h);
  const std::string problem = CheckMemory(cells * (8.0 + 32.0 + 13.0 * LinkBytes),
    "a lattice of spacing " + Number(h) + " over the box of size " + Number(box[1] - box[0]) +
      " x " + Number(box[3] - box[2]) + " x " + Number(box[5] - box[4]) + " (" + Number(cells) +
      " lattice points)",
    "raise LatticeSpacing");
  if (!problem.empty())
  {
    throw Error(problem);
  }
  Pairs pairs;
  pairs.reserve(static_cast<std::size_t>(13 * cells));
  int n[3];
  for (int a = 0; a < 3; ++a)
  {
    n[a] = std::max(0, static_cast<int>(std::floor((box[2 * a + 1] - box[2 * a]) / h + 1e-9)) + 1);
  }
  std::vector<std::int64_t> index(static_cast<std::size_t>(n[0]) * n[1] * n[2], -1);
  auto cell = [&](int i, int j, int k)
  { return i + static_cast<std::size_t>(n[0]) * (j + static_cast<std::size_t>(n[1]) * k); };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        double x[3] = { box[0] + i * h, box[2] + j * h, box[4] + k * h };
        if (inside(x))
        {
          index[cell(i, j, k)] = static_cast<std::int64_t>(network.Masses.size());
          network.Positions.insert(network.Positions.end(), x, x + 3);
          network.Masses.push_back(mass);
        }
      }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const std::int64_t a = index[cell(i, j, k)];
        for (int dk = -1; dk <= 1 && a >= 0; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
            {
              const int ii = i + di, jj = j + dj, kk = k + dk;
              if (ii < 0 || jj < 0 || kk < 0 || ii >= n[0] || jj >= n[1] || kk >= n[2])
                continue;
              const std::int64_t b = index[cell(ii, jj, kk)];
              if (b > a)
                pairs.emplace_back(a, b);
            }
      }
  // A mass with fewer than 6 links (on a thin part: a foot's tip, an edge) is held by too
  // few springs, which resist no bending, to keep its place when the network is struck
  // (with fewer than 4 it hangs by a hinge): it also links to the points up to 2 spacings
  // away.
  std::vector<int> links(network.Masses.size(), 0);
  for (const auto& p : pairs) // each once: the 26 neighbours give each pair once
  {
    ++links[p.first];
    ++links[p.second];
  }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const std::int64_t a = index[cell(i, j, k)];
        if (a < 0 || links[a] >= 6)
          continue;
        for (int dk = -2; dk <= 2; ++dk)
          for (int dj = -2; dj <= 2; ++dj)
            for (int di = -2; di <= 2; ++di)
            {
              const int ii = i + di, jj = j + dj, kk = k + dk;
              if (ii < 0 || jj < 0 || kk < 0 || ii >= n[0] || jj >= n[1] || kk >= n[2])
                continue;
              const std::int64_t b = index[cell(ii, jj, kk)];
              if (b >= 0 && b != a)
                pairs.emplace_back(std::min(a, b), std::max(a, b));
            }
      }
  AddLinks(pairs, prototype, network);
}

void BuildSampledNetwork(const double box[6],
  int samples,
  int neighbours,
  int seed,
  const InsideTest& inside,
  const NearestPoints& nearest,
  const MassLink& prototype,
  double mass,
  MassNetwork& network)
{
  // before any allocation: the samples and their neighbours' links
  const std::string problem =
    CheckMemory(static_cast<double>(samples) * (32.0 + neighbours * LinkBytes),
      std::to_string(samples) + " sampled masses with " + std::to_string(neighbours) +
        " neighbours each",
      "lower NumberOfSamples");
  if (!problem.empty())
  {
    throw Error(problem);
  }
  Pairs pairs;
  std::mt19937 rng(static_cast<unsigned>(seed));
  for (long attempt = 0; network.Masses.size() < static_cast<std::size_t>(samples); ++attempt)
  {
    if (attempt > 1000L * samples)
    {
      throw Error("could not place " + std::to_string(samples) +
                  " samples inside the mesh: is it volumetric and closed?");
    }
    double x[3];
    for (int a = 0; a < 3; ++a)
    {
      x[a] = std::uniform_real_distribution<double>(box[2 * a], box[2 * a + 1])(rng);
    }
    if (inside(x))
    {
      network.Positions.insert(network.Positions.end(), x, x + 3);
      network.Masses.push_back(mass);
    }
  }
  const std::vector<std::vector<std::int64_t>> near = nearest(network.Positions, neighbours + 1);
  for (std::size_t a = 0; a < network.Masses.size(); ++a)
  {
    for (const std::int64_t b : near[a])
    {
      if (b != static_cast<std::int64_t>(a))
        pairs.emplace_back(std::min<std::int64_t>(a, b), std::max<std::int64_t>(a, b));
    }
  }
  AddLinks(pairs, prototype, network);
}

std::vector<int> CutIntoFragments(int fragments, int seed, MassNetwork& network)
{
  const std::size_t n = network.Size();
  std::vector<int> piece(n, 0);
  if (n == 0 || fragments < 1)
  {
    return piece;
  }
  // the seeds: distinct masses, from the raw generator (its output is fixed by the standard)
  std::mt19937 random(static_cast<std::mt19937::result_type>(seed));
  std::vector<std::size_t> seeds;
  while (seeds.size() < std::min<std::size_t>(static_cast<std::size_t>(fragments), n))
  {
    const std::size_t s = random() % n;
    if (std::find(seeds.begin(), seeds.end(), s) == seeds.end())
    {
      seeds.push_back(s);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    double nearest = std::numeric_limits<double>::max();
    for (std::size_t k = 0; k < seeds.size(); ++k)
    {
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = network.Positions[3 * i + a] - network.Positions[3 * seeds[k] + a];
        d2 += d * d;
      }
      if (d2 < nearest)
      {
        nearest = d2;
        piece[i] = static_cast<int>(k);
      }
    }
  }
  // a mass with fewer than 4 links into its own piece would hang from it by a hinge once
  // the others break: it joins the piece it has the most links into (a few passes)
  for (int pass = 0; pass < 4; ++pass)
  {
    std::vector<std::vector<int>> into(n, std::vector<int>(seeds.size(), 0));
    for (const MassLink& l : network.Links)
    {
      ++into[l.A][piece[l.B]];
      ++into[l.B][piece[l.A]];
    }
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto most = std::max_element(into[i].begin(), into[i].end()) - into[i].begin();
      if (into[i][piece[i]] < 4 && into[i][most] > into[i][piece[i]])
      {
        piece[i] = static_cast<int>(most);
        moved = true;
      }
    }
    if (!moved)
    {
      break;
    }
  }
  double shortest = std::numeric_limits<double>::max(), stiffness = 0.0, damping = 0.0;
  for (MassLink& l : network.Links)
  {
    l.BreakingElongation = piece[l.A] != piece[l.B] ? 0.01 : 0.0;
    const double rest = l.RestLength >= 0.0
                          ? l.RestLength
                          : Distance(&network.Positions[3 * l.A], &network.Positions[3 * l.B]);
    shortest = std::min(shortest, rest);
    stiffness += l.Stiffness;
    damping += l.Damping;
  }
  if (network.Contact.Distance <= 0.0 && !network.Links.empty())
  {
    const double links = static_cast<double>(network.Links.size());
    network.Contact = { 0.9 * shortest, stiffness / links, damping / links };
  }
  return piece;
}

void ApplyScenario(MassScenario scenario,
  double layer,
  double duration,
  MassNetwork& network,
  int fragments,
  int seed)
{
  if (scenario == MassScenario::Custom || network.Size() == 0)
  {
    return;
  }
  double box[6] = { std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max() };
  for (std::size_t i = 0; i < network.Size(); ++i)
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(box[2 * a], network.Positions[3 * i + a]);
      box[2 * a + 1] = std::max(box[2 * a + 1], network.Positions[3 * i + a]);
    }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (box[2 * a + 1] - box[2 * a] > box[2 * axis + 1] - box[2 * axis])
      axis = a;
  const double length = box[2 * axis + 1] - box[2 * axis];
  // a quarter spacing past the middle, so that no mass lies on the plane
  const double middle = 0.5 * (box[2 * axis] + box[2 * axis + 1]) + 0.5 * layer;
  network.DriveOfMass.assign(network.Size(), -1);
  network.Drives.assign(3, MassDrive());
  for (std::size_t i = 0; i < network.Size(); ++i)
  {
    const double x = network.Positions[3 * i + axis];
    if (x <= box[2 * axis] + layer)
      network.DriveOfMass[i] = scenario == MassScenario::Drop || scenario == MassScenario::Shatter
                                 ? -1
                               : scenario == MassScenario::PullApart ? 1
                                                                     : 0;
    else if (x >= box[2 * axis + 1] - layer && scenario != MassScenario::Drop &&
             scenario != MassScenario::Shatter)
      network.DriveOfMass[i] = 2;
  }
  switch (scenario)
  {
    case MassScenario::PullApart:
      network.Drives[1].Velocity[axis] = -0.15 * length / duration;
      network.Drives[2].Velocity[axis] = 0.15 * length / duration;
      for (MassLink& l : network.Links)
      {
        const bool across = (network.Positions[3 * l.A + axis] - middle) *
                              (network.Positions[3 * l.B + axis] - middle) <
                            0;
        l.BreakingElongation = across ? 0.05 : 0.0;
      }
      break;
    case MassScenario::Shatter:
      CutIntoFragments(fragments, seed, network);
      [[fallthrough]];
    case MassScenario::Drop:
      network.Gravity[0] = network.Gravity[1] = 0.0;
      network.Gravity[2] = -9.81;
      network.Floor = true;
      network.FloorHeight = box[4] - 0.25 * std::max(box[5] - box[4], 0.1 * length);
      break;
    case MassScenario::Twist:
    {
      MassDrive& turn = network.Drives[2];
      turn.AngularVelocity = 0.5 * Pi / duration;
      std::fill(turn.Axis, turn.Axis + 3, 0.0);
      turn.Axis[axis] = 1.0;
      for (int a = 0; a < 3; ++a)
        turn.Center[a] = 0.5 * (box[2 * a] + box[2 * a + 1]);
      break;
    }
    case MassScenario::PlasticBend:
    {
      // the far end turns 45 degrees about the fixed end's centre over the first half,
      // then is let go: the yielded links keep most of the bend
      const int across = axis == 2 ? 0 : 2; // the bend lies in the plane (axis, across)
      MassDrive& bend = network.Drives[2];
      bend.Until = 0.5 * duration;
      bend.AngularVelocity = 0.25 * Pi / bend.Until;
      std::fill(bend.Axis, bend.Axis + 3, 0.0);
      bend.Axis[3 - axis - across] = axis == 0 ? 1.0 : -1.0;
      for (int a = 0; a < 3; ++a)
        bend.Center[a] = 0.5 * (box[2 * a] + box[2 * a + 1]);
      bend.Center[axis] = box[2 * axis];
      for (MassLink& l : network.Links)
        l.PlasticYield = 0.02;
      network.Drag = std::max(network.Drag, 5.0 * network.Masses[0]); // settles once let go
      break;
    }
  }
}
} // namespace mgm
