// SPDX-License-Identifier: GPL-3.0-or-later
// Contact between masses (MGMMassContact.h) against a brute-force sum, against mechanics
// (momentum, energy, a bounce), and the Shatter scenario's pieces: they break where the
// cut says and do not pass through each other.
#include "MGMError.h"
#include "MGMMassContact.h"
#include "MGMMassInteraction.h"
#include "MGMMassNetworks.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

namespace
{
/// A cube of side masses per edge, spacing 1, linked to its 26 lattice neighbours.
void AddCube(mgm::MassNetwork& n, int side, double x0, double y0, double z0, double k)
{
  const double box[6] = { x0, x0 + side - 1, y0, y0 + side - 1, z0, z0 + side - 1 };
  mgm::MassNetwork cube;
  mgm::MassLink prototype;
  prototype.Stiffness = k;
  prototype.Damping = 2.0;
  mgm::BuildLatticeNetwork(
    box, 1.0, [](const double*) { return true; }, prototype, 1.0, cube);
  const auto offset = static_cast<std::int64_t>(n.Size());
  n.Positions.insert(n.Positions.end(), cube.Positions.begin(), cube.Positions.end());
  n.Masses.insert(n.Masses.end(), cube.Masses.begin(), cube.Masses.end());
  for (mgm::MassLink l : cube.Links)
  {
    l.A += offset;
    l.B += offset;
    n.Links.push_back(l);
  }
}
} // namespace

TEST(MassContact, ForcesEqualABruteForceSum)
{
  const unsigned seed = 20121;
  std::cout << "seed " << seed << "\n";
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  const std::size_t n = 400;
  std::vector<double> x(3 * n), v(3 * n);
  for (double& c : x)
    c = uniform(random);
  for (double& c : v)
    c = uniform(random);
  const mgm::ContactLaw law{ 0.7, 50.0, 1.5 };
  mgm::MassContacts contacts(law);
  contacts.Locate(x.data(), n);
  double energy = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    double f[3] = { 0, 0, 0 }, g[3] = { 0, 0, 0 };
    contacts.AddForce(i, x.data(), v.data(), f);
    for (std::size_t j = 0; j < n; ++j)
    {
      double d[3], r2 = 0.0, closing = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        d[c] = x[3 * j + c] - x[3 * i + c];
        r2 += d[c] * d[c];
      }
      const double r = std::sqrt(r2);
      if (j == i || r >= law.Distance)
        continue;
      for (int c = 0; c < 3; ++c)
        closing += (v[3 * i + c] - v[3 * j + c]) * d[c] / r;
      const double push = std::max(0.0, law.Stiffness * (law.Distance - r) + law.Damping * closing);
      for (int c = 0; c < 3; ++c)
        g[c] -= push * d[c] / r;
      if (j > i)
        energy += 0.5 * law.Stiffness * (law.Distance - r) * (law.Distance - r);
    }
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(f[c], g[c], 1e-12 * (1.0 + std::abs(g[c]))) << "mass " << i;
  }
  EXPECT_NEAR(contacts.Energy(x.data()), energy, 1e-12 * energy);
  EXPECT_GT(energy, 0.0) << "the random masses touch";
}

TEST(MassContact, TwoMassesBounceKeepingMomentumAndEnergy)
{
  // head-on at 2 m/s, no gravity, no damping: they stop short of each other and go back
  mgm::MassNetwork n;
  n.Positions = { 0, 0, 0, 1.5, 0.1, 0 };
  n.Velocities = { 1, 0, 0, -1, 0, 0 };
  n.Masses = { 1.0, 3.0 };
  n.Contact = { 1.0, 400.0, 0.0 };
  mgm::SimulationParameters p;
  p.TimeStep = 1e-4;
  p.StepsPerOutput = 100;
  p.NumberOfOutputs = 100; // 1 s: they touch from 0.25 s to 0.39 s
  const mgm::Motion motion = mgm::Simulate(n, p);
  const double momentum = 1.0 * 1 + 3.0 * -1;
  double closest = 10.0;
  for (std::size_t f = 0; f < motion.Times.size(); ++f)
  {
    const auto& x = motion.Positions[f];
    const auto& u = motion.Velocities[f];
    EXPECT_NEAR(1.0 * u[0] + 3.0 * u[3], momentum, 1e-12);
    EXPECT_NEAR(1.0 * u[1] + 3.0 * u[4], 0.0, 1e-12);
    closest = std::min(closest, std::hypot(x[3] - x[0], x[4] - x[1]));
    EXPECT_NEAR(mgm::Energy(n, x, u, {}), mgm::Energy(n, n.Positions, n.Velocities, {}), 2e-3);
  }
  EXPECT_LT(closest, 1.0) << "they touched";
  EXPECT_GT(closest, 0.8) << "and stopped short";
  const auto& last = motion.Positions.back();
  EXPECT_GT(std::hypot(last[3] - last[0], last[4] - last[1]), 1.5) << "they went back apart";
}

TEST(MassContact, ACubeFallingOnAnotherDoesNotPassThroughIt)
{
  // a 3 x 3 x 3 cube falls on the floor, another from 2 above onto it: with contact no
  // mass of one ever comes near a mass of the other (it lands, then slides off the
  // frictionless top); without, it falls through it
  for (bool contact : { true, false })
  {
    mgm::MassNetwork n;
    AddCube(n, 3, 0, 0, 0, 2000.0);
    AddCube(n, 3, 0.3, 0.2, 4.0, 2000.0);
    n.Gravity[2] = -9.81;
    n.Floor = true;
    n.FloorHeight = -0.5;
    n.FloorStiffness = 1e5;
    if (contact)
      n.Contact = { 0.9, 2000.0, 2.0 };
    mgm::SimulationParameters p;
    p.TimeStep = 5e-4;
    p.StepsPerOutput = 50;
    p.NumberOfOutputs = 60; // 1.5 s: they meet after 0.6 s
    const mgm::Motion motion = mgm::Simulate(n, p);
    double closest = 1e9;
    for (const auto& x : motion.Positions)
      for (std::size_t i = 0; i < 27; ++i)
        for (std::size_t j = 27; j < 54; ++j)
          closest = std::min(closest,
            std::sqrt(std::pow(x[3 * i] - x[3 * j], 2) + std::pow(x[3 * i + 1] - x[3 * j + 1], 2) +
                      std::pow(x[3 * i + 2] - x[3 * j + 2], 2)));
    if (contact)
      EXPECT_GT(closest, 0.7) << "the cubes touch, they do not mix";
    else
      EXPECT_LT(closest, 0.3) << "without contact one passes through the other";
  }
}

TEST(MassContact, ShatterBreaksOnlyBetweenItsPiecesAndTheyDoNotMix)
{
  const double box[6] = { 0.0, 9.0, 0.0, 4.0, 0.0, 3.0 };
  mgm::MassNetwork n;
  mgm::MassLink prototype;
  prototype.Stiffness = 2000.0;
  prototype.Damping = 2.0;
  mgm::BuildLatticeNetwork(
    box, 1.0, [](const double*) { return true; }, prototype, 1.0, n);
  mgm::MassNetwork cut = n;
  const std::vector<int> piece = mgm::CutIntoFragments(4, 7, cut);
  EXPECT_EQ(*std::max_element(piece.begin(), piece.end()), 3);
  for (std::size_t k = 0; k < cut.Links.size(); ++k)
    EXPECT_EQ(
      cut.Links[k].BreakingElongation, piece[cut.Links[k].A] != piece[cut.Links[k].B] ? 0.01 : 0.0);
  EXPECT_DOUBLE_EQ(cut.Contact.Distance, 0.9);
  EXPECT_EQ(cut.Contact.Stiffness, 2000.0);

  mgm::ApplyScenario(mgm::MassScenario::Shatter, 0.5, 3.0, n, 4, 7);
  EXPECT_EQ(n.Gravity[2], -9.81);
  mgm::SimulationParameters p;
  p.TimeStep = 5e-4;
  p.StepsPerOutput = 200;
  p.NumberOfOutputs = 31;
  const mgm::Motion motion = mgm::Simulate(n, p);
  ASSERT_FALSE(motion.Broken.empty()) << "the drop breaks it";
  for (const mgm::BrokenLink& b : motion.Broken)
    EXPECT_NE(piece[b.A], piece[b.B]) << "a link inside a piece broke";
  // no two masses of different pieces closer than half the contact distance, ever
  double closest = 1e9;
  for (const auto& x : motion.Positions)
    for (std::size_t i = 0; i < n.Size(); ++i)
      for (std::size_t j = i + 1; j < n.Size(); ++j)
        if (piece[i] != piece[j])
          closest = std::min(closest,
            std::sqrt(std::pow(x[3 * i] - x[3 * j], 2) + std::pow(x[3 * i + 1] - x[3 * j + 1], 2) +
                      std::pow(x[3 * i + 2] - x[3 * j + 2], 2)));
  EXPECT_GT(closest, 0.45);
}

TEST(MassContact, TheSameOnOneAndTwoThreads)
{
  // 150 x 150 masses 1 apart, in contact with their neighbours at 1.2 (no links): large
  // enough for the loop over the masses to run on two threads
  const int side = 150;
  mgm::MassNetwork n;
  for (int i = 0; i < side * side; ++i)
  {
    n.Positions.insert(n.Positions.end(), { double(i % side), double(i / side), 0.1 * (i % 7) });
    n.Masses.push_back(1.0 + 0.01 * (i % 5));
  }
  n.Contact = { 1.2, 80.0, 0.3 };
  mgm::SimulationParameters p;
  p.TimeStep = 2e-3;
  p.StepsPerOutput = 10;
  p.NumberOfOutputs = 4;
  omp_set_num_threads(1);
  const mgm::Motion one = mgm::Simulate(n, p);
  omp_set_num_threads(2);
  const mgm::Motion two = mgm::Simulate(n, p);
  EXPECT_EQ(one.Positions, two.Positions);
  EXPECT_EQ(one.Velocities, two.Velocities);
  EXPECT_NE(one.Positions.back(), n.Positions) << "the contacts push the masses";
}

TEST(MassContact, TextFormat)
{
  std::istringstream text("mass 0 0 0 1\nmass 2 0 0 1\ncontact 0.8 500 2\n");
  const mgm::MassNetwork n = mgm::ReadMassNetwork(text, "net.txt");
  EXPECT_EQ(n.Contact.Distance, 0.8);
  EXPECT_EQ(n.Contact.Stiffness, 500);
  EXPECT_EQ(n.Contact.Damping, 2);
  std::istringstream bad("mass 0 0 0 1\ncontact 0.8\n");
  try
  {
    mgm::ReadMassNetwork(bad, "net.txt");
    FAIL() << "accepted a contact without stiffness";
  }
  catch (const mgm::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("net.txt:2: expected 'contact DISTANCE STIFFNESS"),
      std::string::npos)
      << e.what();
  }
  mgm::MassNetwork negative = n;
  negative.Contact.Stiffness = -1.0;
  mgm::SimulationParameters p;
  try
  {
    mgm::Simulate(negative, p);
    FAIL() << "accepted a negative contact stiffness";
  }
  catch (const mgm::Error& e)
  {
    EXPECT_NE(
      std::string(e.what()).find("the contact has distance 0.8, stiffness -1"), std::string::npos)
      << e.what();
  }
}
