// SPDX-License-Identifier: GPL-3.0-or-later
// The mass-interaction model against mechanics: the analytic period of a two-mass
// spring, energy, breaking and plasticity, the floor, determinism, refused input.
#include "MGMError.h"
#include "MGMMassInteraction.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <sstream>

namespace
{
constexpr double Pi = 3.14159265358979323846;

mgm::MassNetwork TwoMasses(double m1, double m2, double k, double stretch)
{
  mgm::MassNetwork n;
  n.Positions = { 0, 0, 0, 1.0 + stretch, 0, 0 };
  n.Masses = { m1, m2 };
  mgm::MassLink l;
  l.A = 0;
  l.B = 1;
  l.Stiffness = k;
  l.RestLength = 1.0;
  n.Links = { l };
  return n;
}

double Distance(const std::vector<double>& x)
{
  return std::sqrt(std::pow(x[3] - x[0], 2) + std::pow(x[4] - x[1], 2) + std::pow(x[5] - x[2], 2));
}
} // namespace

TEST(MassInteraction, TwoMassSpringHasTheAnalyticPeriodAndKeepsItsEnergy)
{
  const double m1 = 1.0, m2 = 2.0, k = 50.0;
  const double period = 2 * Pi / std::sqrt(k * (m1 + m2) / (m1 * m2));
  const mgm::MassNetwork network = TwoMasses(m1, m2, k, 0.1);
  mgm::SimulationParameters p;
  p.TimeStep = period / 200;
  p.StepsPerOutput = 1;
  p.NumberOfOutputs = 11 * 200 + 50;
  const mgm::Motion motion = mgm::Simulate(network, p);
  // upward zero crossings of the stretch, interpolated linearly
  std::vector<double> crossings;
  double energy0 = mgm::Energy(network, motion.Positions[0], motion.Velocities[0], {}), drift = 0.0;
  for (std::size_t f = 1; f < motion.Times.size(); ++f)
  {
    const double a = Distance(motion.Positions[f - 1]) - 1.0,
                 b = Distance(motion.Positions[f]) - 1.0;
    if (a < 0 && b >= 0)
      crossings.push_back(
        motion.Times[f - 1] + (motion.Times[f] - motion.Times[f - 1]) * (-a) / (b - a));
    drift = std::max(drift,
      std::abs(mgm::Energy(network, motion.Positions[f], motion.Velocities[f], {}) / energy0 - 1));
  }
  ASSERT_GE(crossings.size(), 11u);
  const double measured = (crossings[10] - crossings[0]) / 10;
  EXPECT_NEAR(measured / period, 1.0, 0.01)
    << "measured " << measured << " s, analytic " << period << " s";
  // velocity Verlet: the energy error is bounded, of order (omega dt)^2 = (2 pi / 200)^2 ~ 1e-3
  EXPECT_LT(drift, 1e-3) << "largest relative energy error over 10 periods";
}

TEST(MassInteraction, LinkBreaksAtTheFirstOutputPastItsThresholdAndNeverHeals)
{
  // A fixed at the origin; B driven on the circle of centre (1,0,0) and radius 1 from
  // (2,0,0): the distance 2 cos(w t / 2) shrinks to 0 and comes back to 2.
  mgm::MassNetwork n = TwoMasses(1.0, 1.0, 10.0, 1.0);
  n.Links[0].RestLength = 2.0;
  n.Links[0].BreakingElongation = 0.3;
  n.DriveOfMass = { 0, 1 };
  n.Drives.resize(2);
  n.Drives[1].AngularVelocity = Pi;
  n.Drives[1].Axis[0] = 0;
  n.Drives[1].Axis[2] = 1;
  n.Drives[1].Center[0] = 1.0;
  mgm::SimulationParameters p;
  p.TimeStep = 1e-3;
  p.StepsPerOutput = 50;
  p.NumberOfOutputs = 43; // to t = 2.1 s
  const mgm::Motion motion = mgm::Simulate(n, p);
  ASSERT_EQ(motion.Broken.size(), 1u);
  double expected = -1;
  for (std::size_t f = 0; f < motion.Times.size() && expected < 0; ++f)
    if (std::abs(Distance(motion.Positions[f]) / 2.0 - 1.0) > 0.3)
      expected = motion.Times[f];
  EXPECT_DOUBLE_EQ(motion.Broken[0].Time, expected);
  for (std::size_t f = 0; f < motion.Times.size(); ++f)
    EXPECT_EQ(motion.Intact[f][0] != 0, motion.Times[f] < expected) << "frame " << f;
  EXPECT_NEAR(Distance(motion.Positions[40]), 2.0, 1e-9)
    << "at t = 2 s the length is back to rest, still broken";
}

TEST(MassInteraction, PlasticLinkKeepsItsNewLength)
{
  mgm::MassNetwork n = TwoMasses(1.0, 1.0, 100.0, 0.0);
  n.Links[0].Damping = 2.0;
  n.Links[0].PlasticYield = 0.05;
  n.Velocities = { 0, 0, 0, 3.0, 0, 0 };
  n.DriveOfMass = { 0, -1 };
  n.Drives.resize(1);
  mgm::SimulationParameters p;
  p.TimeStep = 1e-3;
  p.StepsPerOutput = 100;
  p.NumberOfOutputs = 100;
  const mgm::Motion motion = mgm::Simulate(n, p);
  EXPECT_GT(Distance(motion.Positions.back()), 1.1) << "the link should rest longer after yielding";
  const mgm::Motion elastic = mgm::Simulate(TwoMasses(1.0, 1.0, 100.0, 0.0), p);
  EXPECT_NEAR(Distance(elastic.Positions.back()), 1.0, 1e-12);
}

TEST(MassInteraction, FloorStopsAFallingMass)
{
  mgm::MassNetwork n;
  n.Positions = { 0, 0, 1.0 };
  n.Masses = { 1.0 };
  n.Gravity[2] = -9.81;
  n.Floor = true;
  n.FloorHeight = 0.0;
  mgm::SimulationParameters p;
  p.TimeStep = 1e-3;
  p.StepsPerOutput = 20;
  p.NumberOfOutputs = 150;
  const mgm::Motion motion = mgm::Simulate(n, p);
  double lowest = 1.0;
  for (const auto& x : motion.Positions)
    lowest = std::min(lowest, x[2]);
  EXPECT_LT(lowest, 0.0);
  EXPECT_GT(lowest, -0.05) << "penetration stays small";
  EXPECT_NEAR(motion.Positions.back()[2], -9.81 / 1e4, 2e-3) << "it comes to rest on the floor";
}

TEST(MassInteraction, IdenticalOutputForIdenticalParametersAndThreadCounts)
{
  // 150 x 150 masses: large enough for the parallel loops to run on two threads
  const int side = 150;
  mgm::MassNetwork n;
  for (int i = 0; i < side * side; ++i)
  {
    n.Positions.insert(n.Positions.end(), { double(i % side), double(i / side), 0.1 * (i % 7) });
    n.Masses.push_back(1.0 + 0.01 * (i % 5));
  }
  for (int i = 0; i < side * side; ++i)
    for (int j : { i + 1, i + side, i + side + 1 })
      if (j < side * side && (j == i + side || (i % side) != side - 1))
      {
        mgm::MassLink l;
        l.A = i;
        l.B = j;
        l.Stiffness = 80.0;
        l.Damping = 0.3;
        l.BreakingElongation = 0.02;
        n.Links.push_back(l);
      }
  n.Gravity[2] = -9.81;
  n.Floor = true;
  n.FloorHeight = -2.0;
  mgm::SimulationParameters p;
  p.TimeStep = 2e-3;
  p.StepsPerOutput = 10;
  p.NumberOfOutputs = 60; // 1.2 s: it reaches the floor at 0.64 s
  omp_set_num_threads(1);
  const mgm::Motion one = mgm::Simulate(n, p);
  omp_set_num_threads(2);
  const mgm::Motion two = mgm::Simulate(n, p), again = mgm::Simulate(n, p);
  omp_set_num_threads(3); // the chunks taken in turn by three threads, in any order
  const mgm::Motion three = mgm::Simulate(n, p);
  omp_set_num_threads(2);
  EXPECT_EQ(one.Positions, three.Positions);
  EXPECT_EQ(one.Positions, two.Positions);
  EXPECT_EQ(one.Velocities, two.Velocities);
  EXPECT_EQ(two.Positions, again.Positions);
  EXPECT_GT(one.Broken.size(), 0u) << "the drop on the floor breaks links";
  ASSERT_EQ(one.Broken.size(), two.Broken.size());
  for (std::size_t b = 0; b < one.Broken.size(); ++b)
    EXPECT_EQ(one.Broken[b].Time, two.Broken[b].Time);
}

TEST(MassInteraction, RefusesBadNetworks)
{
  mgm::SimulationParameters p;
  auto message = [&](const mgm::MassNetwork& n)
  {
    try
    {
      mgm::Simulate(n, p);
    }
    catch (const mgm::Error& e)
    {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message(mgm::MassNetwork()).find("no masses"), std::string::npos);
  mgm::MassNetwork negative = TwoMasses(-1.0, 1.0, 1.0, 0.0);
  EXPECT_NE(message(negative).find("mass 0 is -1"), std::string::npos) << message(negative);
  mgm::MassNetwork soft = TwoMasses(1.0, 1.0, -5.0, 0.0);
  EXPECT_NE(message(soft).find("stiffness -5"), std::string::npos) << message(soft);
  mgm::MassNetwork stiff = TwoMasses(1.0, 1.0, 1e6, 0.0);
  p.TimeStep = 0.01;
  const std::string m = message(stiff);
  std::ostringstream bound;
  bound << mgm::StabilityBound(stiff);
  EXPECT_NE(m.find("stability bound " + bound.str()), std::string::npos) << m;
  EXPECT_NEAR(mgm::StabilityBound(stiff), 2.0 / std::sqrt(2e6), 1e-15);
}

TEST(MassInteraction, TextFormat)
{
  std::istringstream text(
    "# a pendulum\nmass 0 0 0 1 fixed\nmass 1 0 0 0.5\nlink 0 1 100 0.1 -1 0.5\n"
    "gravity 0 0 -9.81\nfloor -3 2000\n");
  const mgm::MassNetwork n = mgm::ReadMassNetwork(text, "pendulum.txt");
  ASSERT_EQ(n.Size(), 2u);
  EXPECT_EQ(n.DriveOfMass, (std::vector<int>{ 0, -1 }));
  EXPECT_EQ(n.Links[0].BreakingElongation, 0.5);
  EXPECT_EQ(n.Gravity[2], -9.81);
  EXPECT_TRUE(n.Floor);
  EXPECT_EQ(n.FloorStiffness, 2000);
  for (const char* bad :
    { "mass 0 0 1\n", "link 0 1\n", "spring 0 1 2 3\n", "mass 0 0 0 1 heavy\n" })
  {
    std::istringstream in(std::string("# ok\n") + bad);
    try
    {
      mgm::ReadMassNetwork(in, "net.txt");
      FAIL() << "accepted: " << bad;
    }
    catch (const mgm::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("net.txt:2:"), std::string::npos) << e.what();
    }
  }
}
