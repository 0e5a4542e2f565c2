// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary checks and resource limits of MGMValidation.h, and the core checks that
// use them (mass networks, surfaces for TetGen), against hand-made hostile input.
#include "MGMError.h"
#include "MGMMassInteraction.h"
#include "MGMTetrahedralization.h"
#include "MGMValidation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Inf = std::numeric_limits<double>::infinity();

std::string Label(std::size_t i)
{
  return "point " + std::to_string(i);
}

/// A two-mass network, valid, for the tests to spoil.
mgm::MassNetwork TwoMasses()
{
  mgm::MassNetwork network;
  network.Positions = { 0, 0, 0, 1, 0, 0 };
  network.Masses = { 1, 1 };
  mgm::MassLink link;
  link.A = 0;
  link.B = 1;
  link.Stiffness = 10;
  network.Links = { link };
  return network;
}

std::string SimulationError(const mgm::MassNetwork& network, mgm::SimulationParameters parameters = {})
{
  try
  {
    mgm::Simulate(network, parameters);
  }
  catch (const mgm::Error& e)
  {
    return e.what();
  }
  return "(no error)";
}

/// The unit cube as 12 triangles.
void Cube(std::vector<double>& points, std::vector<std::int64_t>& triangles)
{
  points = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1 };
  triangles = { 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7,
    2, 7, 6, 3, 0, 4, 3, 4, 7 };
}

std::string TetrahedralizationError(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles,
  const mgm::TetrahedralizationParameters& parameters)
{
  try
  {
    mgm::Tetrahedralize(points, triangles, parameters);
  }
  catch (const mgm::Error& e)
  {
    return e.what();
  }
  return "(no error)";
}
} // namespace

TEST(Validation, CoordinatesMustBeFiniteAndWithin1e150)
{
  const double good[6] = { 0, 1, 2, -1e150, 1e150, 3 };
  EXPECT_EQ(mgm::CheckCoordinates(good, 2, Label), "");
  for (double bad : { NaN, Inf, -Inf, 1e300, -2e150 })
  {
    const double xyz[6] = { 0, 0, 0, 1, bad, 1 };
    const std::string message = mgm::CheckCoordinates(xyz, 2, Label);
    EXPECT_EQ(message.find("point 1 has"), 0u) << message;
    EXPECT_NE(message.find(std::isfinite(bad) ? "rescale" : "non-finite"), std::string::npos)
      << message;
  }
}

TEST(Validation, IdsFromDoublesAreIntegersFrom0Below2To63)
{
  std::int64_t id = -7;
  EXPECT_TRUE(mgm::IdFromDouble(0.0, id) && id == 0);
  EXPECT_TRUE(mgm::IdFromDouble(9007199254740992.0, id) && id == 9007199254740992);
  for (double bad : { -3.0, -1.0, 0.5, NaN, Inf, 1e30, 9223372036854775808.0 })
  {
    EXPECT_FALSE(mgm::IdFromDouble(bad, id)) << bad;
  }
}

TEST(Validation, AssociationIdsMustNameRestParticles)
{
  const std::int64_t ids[6] = { 10, -1, 12, 10, 99, -1 };
  std::unordered_map<std::int64_t, std::int64_t> index{ { 10, 0 }, { 12, 1 } };
  std::vector<std::int64_t> indices;
  const std::string message = mgm::IdsToIndices(ids, 6, 2, index, 2, "MGM_ParticleIds", indices);
  EXPECT_NE(message.find("names particle 99 (tuple 2, component 0)"), std::string::npos) << message;
  EXPECT_EQ(mgm::IdsToIndices(ids, 4, 2, index, 2, "MGM_ParticleIds", indices), "");
  EXPECT_EQ(indices, (std::vector<std::int64_t>{ 0, -1, 1, 0 }));
  // ids as indices: beyond the particles, or negative but not -1
  const std::int64_t plain[3] = { 0, 2, -5 };
  EXPECT_NE(mgm::IdsToIndices(plain, 2, 1, {}, 2, "a", indices).find("particle 2"), std::string::npos);
  EXPECT_NE(mgm::IdsToIndices(plain + 2, 1, 1, {}, 2, "a", indices).find("particle -5"), std::string::npos);
}

TEST(Validation, ConnectivityMustNameExistingPoints)
{
  const std::int64_t offsets[3] = { 0, 4, 8 };
  const std::int64_t good[8] = { 0, 1, 2, 3, 1, 2, 3, 4 };
  EXPECT_EQ(mgm::CheckConnectivity(offsets, 2, good, 8, 5), "");
  for (std::int64_t bad : { -1, 5, 99 })
  {
    std::int64_t cells[8] = { 0, 1, 2, 3, 1, 2, 3, bad };
    const std::string message = mgm::CheckConnectivity(offsets, 2, cells, 8, 5);
    EXPECT_NE(message.find("cell 1 refers to point " + std::to_string(bad)), std::string::npos)
      << message;
  }
  const std::int64_t broken[3] = { 0, 4, 9 };
  EXPECT_NE(mgm::CheckConnectivity(broken, 2, good, 8, 5).find("broken offsets"), std::string::npos);
}

TEST(Validation, ParametersMustBeFinite)
{
  EXPECT_EQ(mgm::CheckFinite({ { "Cutoff", -1.0 }, { "Beta", 0.5 } }), "");
  const std::string message = mgm::CheckFinite({ { "Cutoff", 1.0 }, { "Beta", NaN } });
  EXPECT_EQ(message.find("the parameter Beta is nan"), 0u) << message;
}

TEST(Validation, MemoryLimitNamesTheEstimateAndHowToRaiseIt)
{
  EXPECT_EQ(mgm::CheckMemory(1e6, "a small thing", "no"), "");
  const std::string message = mgm::CheckMemory(1e15, "keeping it all", "lower K");
  EXPECT_NE(message.find("keeping it all would take about 9.54e+08 MiB"), std::string::npos)
    << message;
  EXPECT_NE(message.find("MGM_MEMORY_LIMIT_MIB"), std::string::npos);
}

TEST(Validation, MassNetworksRefuseNonFiniteAndNegativeValues)
{
  const std::vector<std::pair<std::function<void(mgm::MassNetwork&)>, std::string>> cases = {
    { [](mgm::MassNetwork& n) { n.Positions[1] = NaN; }, "mass 0 has a non-finite position" },
    { [](mgm::MassNetwork& n) { n.Positions[3] = Inf; }, "mass 1 has a non-finite position" },
    { [](mgm::MassNetwork& n) { n.Positions[3] = 1e300; }, "mass 1 has a coordinate beyond" },
    { [](mgm::MassNetwork& n) { n.Links[0].RestLength = Inf; }, "has rest length inf" },
    { [](mgm::MassNetwork& n) { n.Links[0].RestLength = NaN; }, "has rest length nan" },
    { [](mgm::MassNetwork& n) { n.Links[0].BreakingElongation = -1; }, "breaking elongation -1" },
    { [](mgm::MassNetwork& n) { n.Links[0].PlasticYield = NaN; }, "plastic yield nan" },
    { [](mgm::MassNetwork& n) { n.Gravity[2] = NaN; }, "the parameter gravity z is nan" },
    { [](mgm::MassNetwork& n) { n.Gravity[0] = -Inf; }, "the parameter gravity x is -inf" },
    { [](mgm::MassNetwork& n) { n.Floor = true; n.FloorHeight = NaN; }, "floor height is nan" },
    { [](mgm::MassNetwork& n) { n.Floor = true; n.FloorStiffness = -5; }, "the floor has stiffness -5" },
    { [](mgm::MassNetwork& n) { n.Links[0].B = 0; }, "does not join two different masses" },
  };
  for (const auto& c : cases)
  {
    mgm::MassNetwork network = TwoMasses();
    c.first(network);
    const std::string message = SimulationError(network);
    EXPECT_NE(message.find(c.second), std::string::npos) << message;
  }
  EXPECT_EQ(SimulationError(TwoMasses()), "(no error)");
}

TEST(Validation, SimulationsPastTheWorkLimitAreRefusedBeforeTheyStart)
{
  mgm::SimulationParameters parameters;
  parameters.StepsPerOutput = std::numeric_limits<int>::max();
  parameters.NumberOfOutputs = 3;
  const std::string message = SimulationError(TwoMasses(), parameters);
  EXPECT_NE(message.find("4.29e+09 integration steps"), std::string::npos) << message;
  EXPECT_NE(message.find("MGM_WORK_LIMIT"), std::string::npos) << message;
  parameters.StepsPerOutput = 1;
  parameters.NumberOfOutputs = std::numeric_limits<int>::max();
  EXPECT_NE(SimulationError(TwoMasses(), parameters).find("integration steps"), std::string::npos);
}

TEST(Validation, SimulationsThatDivergeStopAndSaySo)
{
  mgm::MassNetwork network = TwoMasses();
  network.Gravity[2] = -1e150; // finite, but the masses leave the range the checks allow
  mgm::SimulationParameters parameters;
  parameters.TimeStep = 0.4; // within the stability bound (0.44 s)
  const std::string message = SimulationError(network, parameters);
  EXPECT_NE(message.find("diverged at output frame"), std::string::npos) << message;
}

TEST(Validation, ProgressCanStopASimulation)
{
  mgm::SimulationParameters parameters;
  int calls = 0;
  parameters.Progress = [&calls](double) { return ++calls < 3; };
  EXPECT_NE(SimulationError(TwoMasses(), parameters).find("stopped at frame 3"), std::string::npos);
  EXPECT_EQ(calls, 3);
}

TEST(Validation, NetworkFilesRefuseNegativeRestLengthsOtherThanMinus1)
{
  std::istringstream text("mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0 -3\n");
  try
  {
    mgm::ReadMassNetwork(text, "net.txt");
    FAIL() << "a rest length of -3 was accepted";
  }
  catch (const mgm::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("net.txt:3: the rest length -3 is negative"), std::string::npos)
      << e.what();
  }
  std::istringstream initial("mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0 -1\n");
  EXPECT_EQ(mgm::ReadMassNetwork(initial, "net.txt").Links[0].RestLength, -1.0);
}

TEST(Validation, TetGenGetsOnlySurfacesAndSettingsItEndsOn)
{
  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  mgm::TetrahedralizationParameters parameters;
  Cube(points, triangles);
  points.insert(points.end(), { NaN, 0, 0 }); // an unused NaN point still reaches TetGen
  EXPECT_NE(TetrahedralizationError(points, triangles, parameters).find("point 8 has the coordinate nan"),
    std::string::npos);
  Cube(points, triangles);
  points[4] = 1e40;
  EXPECT_NE(TetrahedralizationError(points, triangles, parameters).find("within +-1e15"), std::string::npos);
  for (std::int64_t bad : { std::int64_t(99), std::int64_t(-1) })
  {
    Cube(points, triangles);
    triangles[5] = bad;
    const std::string message = TetrahedralizationError(points, triangles, parameters);
    EXPECT_NE(message.find("triangle 1 refers to point " + std::to_string(bad)), std::string::npos)
      << message;
    std::vector<double> repaired = points;
    EXPECT_THROW(mgm::RepairSelfIntersections(repaired, triangles), mgm::Error);
  }
  Cube(points, triangles);
  for (double ratio : { 0.5, 0.9, NaN })
  {
    parameters.RadiusEdgeRatio = ratio;
    EXPECT_NE(TetrahedralizationError(points, triangles, parameters).find("RadiusEdgeRatio"),
      std::string::npos);
  }
  parameters.RadiusEdgeRatio = 1.4;
  parameters.PreserveSurface = false;
  parameters.MaximumVolume = 1e-12;
  EXPECT_NE(TetrahedralizationError(points, triangles, parameters).find("about 2e+12 tetrahedra"),
    std::string::npos);
  parameters.PreserveSurface = true;
  parameters.MaximumVolume = 0.01;
  EXPECT_NE(TetrahedralizationError(points, triangles, parameters).find("MaximumVolume 0.01 is not met"),
    std::string::npos);
  parameters.PreserveSurface = false;
  EXPECT_EQ(TetrahedralizationError(points, triangles, parameters), "(no error)");
}
