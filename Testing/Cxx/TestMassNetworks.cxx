// SPDX-License-Identifier: GPL-3.0-or-later
// The networks of the mass-interaction source (paper 3.1), without VTK: the lattice holds
// exactly the lattice points inside the volume, linked to their 26 neighbours (against a
// brute-force count); samples lie inside, each linked to its k nearest, the same for the
// same seed; the memory guard speaks before allocating; scenarios drive the end layers.
#include "MGMError.h"
#include "MGMGeometry.h"
#include "MGMMassNetworks.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace
{
bool InBall(const double* x)
{
  const double c[3] = { 1.0, 0.6, 0.5 };
  return mgm::Distance(x, c) <= 0.9;
}

/// The k nearest of every point by sorting all distances (ties: lower index).
std::vector<std::vector<std::int64_t>> BruteNearest(const std::vector<double>& points, int count)
{
  const std::size_t n = points.size() / 3;
  std::vector<std::vector<std::int64_t>> result(n);
  for (std::size_t a = 0; a < n; ++a)
  {
    std::vector<std::int64_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(),
      order.end(),
      [&](std::int64_t i, std::int64_t j)
      {
        return mgm::Distance(&points[3 * a], &points[3 * i]) <
               mgm::Distance(&points[3 * a], &points[3 * j]);
      });
    order.resize(std::min<std::size_t>(count, n));
    result[a] = order;
  }
  return result;
}
} // namespace

TEST(MassNetworks, TheLatticeHoldsThePointsInsideLinkedToTheir26Neighbours)
{
  const double box[6] = { 0.0, 2.0, 0.0, 1.2, 0.0, 1.0 };
  const double h = 0.25;
  EXPECT_EQ(mgm::LatticePointCount(box, h), 9.0 * 5.0 * 5.0);
  mgm::MassLink prototype;
  prototype.Stiffness = 7.0;
  mgm::MassNetwork network;
  mgm::BuildLatticeNetwork(box, h, InBall, prototype, 0.3, network);
  // brute force: every lattice point, inside or not
  std::vector<std::array<int, 3>> inside;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 9; ++i)
      {
        const double x[3] = { i * h, j * h, k * h };
        if (InBall(x))
        {
          inside.push_back({ i, j, k });
        }
      }
  ASSERT_EQ(network.Size(), inside.size());
  std::size_t expectedLinks = 0;
  for (std::size_t a = 0; a < inside.size(); ++a)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_DOUBLE_EQ(network.Positions[3 * a + c], inside[a][c] * h);
    }
    EXPECT_EQ(network.Masses[a], 0.3);
    for (std::size_t b = a + 1; b < inside.size(); ++b)
    {
      int far = 0;
      for (int c = 0; c < 3; ++c)
      {
        far = std::max(far, std::abs(inside[a][c] - inside[b][c]));
      }
      expectedLinks += far == 1;
    }
  }
  EXPECT_EQ(network.Links.size(), expectedLinks);
  std::set<std::pair<std::int64_t, std::int64_t>> seen;
  for (const mgm::MassLink& l : network.Links)
  {
    EXPECT_LT(l.A, l.B);
    EXPECT_TRUE(seen.emplace(l.A, l.B).second) << "a link twice";
    EXPECT_LE(mgm::Distance(&network.Positions[3 * l.A], &network.Positions[3 * l.B]),
      h * std::sqrt(3.0) * (1 + 1e-12));
    EXPECT_EQ(l.Stiffness, 7.0);
  }
}

TEST(MassNetworks, AHugeLatticeIsRefusedBeforeItIsBuilt)
{
  const double box[6] = { 0, 1, 0, 1, 0, 1 };
  mgm::MassNetwork network;
  try
  {
    mgm::BuildLatticeNetwork(box, 1e-4, InBall, mgm::MassLink(), 1.0, network);
    FAIL() << "10^12 lattice points were accepted";
  }
  catch (const mgm::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("raise LatticeSpacing"), std::string::npos) << e.what();
  }
  EXPECT_EQ(network.Size(), 0u);
}

TEST(MassNetworks, SamplesLieInsideEachLinkedToItsNearest)
{
  const std::uint32_t seed = mgm::test::Seed(77);
  const double box[6] = { 0.0, 2.0, 0.0, 1.2, 0.0, 1.0 };
  mgm::MassNetwork network, again, other;
  mgm::BuildSampledNetwork(box, 60, 4, seed, InBall, BruteNearest, mgm::MassLink(), 1.0, network);
  mgm::BuildSampledNetwork(box, 60, 4, seed, InBall, BruteNearest, mgm::MassLink(), 1.0, again);
  mgm::BuildSampledNetwork(box, 60, 4, seed + 1, InBall, BruteNearest, mgm::MassLink(), 1.0, other);
  ASSERT_EQ(network.Size(), 60u);
  EXPECT_EQ(network.Positions, again.Positions);
  EXPECT_NE(network.Positions, other.Positions);
  std::vector<int> degree(60, 0);
  for (const mgm::MassLink& l : network.Links)
  {
    ++degree[l.A];
    ++degree[l.B];
  }
  const auto nearest = BruteNearest(network.Positions, 5);
  for (std::size_t a = 0; a < 60; ++a)
  {
    EXPECT_TRUE(InBall(&network.Positions[3 * a])) << "sample " << a;
    EXPECT_GE(degree[a], 4) << "sample " << a;
    for (std::int64_t b : nearest[a])
    {
      if (b != static_cast<std::int64_t>(a))
      {
        const auto lo = std::min<std::int64_t>(a, b), hi = std::max<std::int64_t>(a, b);
        EXPECT_TRUE(std::any_of(network.Links.begin(),
          network.Links.end(),
          [&](const mgm::MassLink& l) { return l.A == lo && l.B == hi; }))
          << a << " is not linked to its near neighbour " << b;
      }
    }
  }
  const double empty[6] = { 5, 6, 5, 6, 5, 6 }; // nothing of the ball in it
  mgm::MassNetwork none;
  EXPECT_THROW(
    mgm::BuildSampledNetwork(empty, 3, 2, seed, InBall, BruteNearest, mgm::MassLink(), 1.0, none),
    mgm::Error);
}

TEST(MassNetworks, PullApartDrivesTheEndsApartAndBreaksTheMiddle)
{
  const double box[6] = { 0.0, 4.0, 0.0, 1.0, 0.0, 1.0 };
  mgm::MassNetwork network;
  mgm::BuildLatticeNetwork(
    box, 0.5, [](const double*) { return true; }, mgm::MassLink(), 1.0, network);
  mgm::ApplyScenario(mgm::MassScenario::PullApart, 0.25, 2.0, network);
  ASSERT_EQ(network.DriveOfMass.size(), network.Size());
  for (std::size_t i = 0; i < network.Size(); ++i)
  {
    const double x = network.Positions[3 * i];
    EXPECT_EQ(network.DriveOfMass[i], x <= 0.25 ? 1 : x >= 3.75 ? 2 : -1) << "mass at x = " << x;
  }
  // 0.15 of the length each way over the run: to 1.3 times the length
  EXPECT_DOUBLE_EQ(network.Drives[1].Velocity[0], -0.15 * 4.0 / 2.0);
  EXPECT_DOUBLE_EQ(network.Drives[2].Velocity[0], 0.15 * 4.0 / 2.0);
  for (const mgm::MassLink& l : network.Links)
  {
    const double middle = 2.0 + 0.25;
    const bool across =
      (network.Positions[3 * l.A] - middle) * (network.Positions[3 * l.B] - middle) < 0;
    EXPECT_EQ(l.BreakingElongation, across ? 0.05 : 0.0);
  }
  mgm::MassNetwork dropped;
  mgm::BuildLatticeNetwork(
    box, 0.5, [](const double*) { return true; }, mgm::MassLink(), 1.0, dropped);
  mgm::ApplyScenario(mgm::MassScenario::Drop, 0.25, 2.0, dropped);
  EXPECT_EQ(dropped.Gravity[2], -9.81);
  EXPECT_TRUE(dropped.Floor);
  EXPECT_LT(dropped.FloorHeight, 0.0);
  EXPECT_TRUE(std::all_of(
    dropped.DriveOfMass.begin(), dropped.DriveOfMass.end(), [](int d) { return d < 0; }))
    << "nothing is driven in a drop";
}
