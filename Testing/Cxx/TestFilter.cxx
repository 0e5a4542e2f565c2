// SPDX-License-Identifier: GPL-3.0-or-later
// Filtering and clusters (paper 4.1.2) against references written here.
#include "MGMError.h"
#include "MGMFilter.h"
#include "MGMGeometry.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace
{
/// The COUNT rule through the core's Select.
void SelectBest(const std::int64_t* floodIds,
  const double* floodWeights,
  std::size_t nodes,
  int width,
  const double* coefficients,
  std::size_t particles,
  int count,
  std::int64_t* ids,
  double* weights)
{
  mgm::FilterInput input;
  input.FloodIds = floodIds;
  input.FloodWeights = floodWeights;
  input.NumberOfNodes = nodes;
  input.FloodWidth = width;
  input.Coefficients = coefficients;
  input.NumberOfParticles = particles;
  mgm::FilterParameters parameters;
  parameters.Count = count;
  mgm::Select(input, parameters, ids, weights);
}

struct Candidates
{
  std::vector<std::int64_t> Ids;
  std::vector<double> Weights;
};

/// Random flood output: each node lists up to `width` distinct particles, -1 padded.
Candidates RandomFlood(std::size_t nodes, int width, std::size_t particles, std::mt19937& rng)
{
  Candidates c;
  std::uniform_real_distribution<double> weight(0.0, 5.0);
  std::uniform_int_distribution<int> present(0, width);
  for (std::size_t i = 0; i < nodes; ++i)
  {
    std::vector<std::int64_t> all(particles);
    for (std::size_t j = 0; j < particles; ++j)
    {
      all[j] = static_cast<std::int64_t>(j);
    }
    std::shuffle(all.begin(), all.end(), rng);
    const int k = present(rng);
    for (int s = 0; s < width; ++s)
    {
      c.Ids.push_back(s < k ? all[s] : -1);
      c.Weights.push_back(s < k ? weight(rng) : -1.0);
    }
  }
  return c;
}
} // namespace

TEST(Filter, BestWithCoefficientsMatchesSorting)
{
  std::mt19937 rng(mgm::test::Seed(31337));
  const int width = 6;
  const std::size_t nodes = 3000, particles = 20;
  const Candidates flood = RandomFlood(nodes, width, particles, rng);
  std::vector<double> coefficients(particles);
  std::uniform_real_distribution<double> c(0.2, 3.0);
  for (double& x : coefficients)
  {
    x = c(rng);
  }
  for (int count : { 1, 3, 6 })
  {
    std::vector<std::int64_t> ids(nodes * count);
    std::vector<double> weights(nodes * count);
    SelectBest(flood.Ids.data(),
      flood.Weights.data(),
      nodes,
      width,
      coefficients.data(),
      particles,
      count,
      ids.data(),
      weights.data());
    for (std::size_t i = 0; i < nodes; ++i)
    {
      std::vector<std::pair<double, std::int64_t>> expected;
      for (int s = 0; s < width; ++s)
      {
        const std::int64_t j = flood.Ids[i * width + s];
        if (j >= 0)
        {
          expected.emplace_back(flood.Weights[i * width + s] * coefficients[j], j);
        }
      }
      std::sort(expected.begin(), expected.end());
      for (int s = 0; s < count; ++s)
      {
        const bool present = static_cast<std::size_t>(s) < expected.size();
        ASSERT_EQ(ids[i * count + s], present ? expected[s].second : -1)
          << "node " << i << " count " << count;
        ASSERT_EQ(weights[i * count + s], present ? expected[s].first : -1.0);
      }
    }
  }
}

TEST(Filter, SameResultOnOneAndTwoThreads)
{
  std::mt19937 rng(mgm::test::Seed(99));
  const Candidates flood = RandomFlood(60000, 8, 50, rng);
  std::vector<std::int64_t> ids1(60000 * 3), ids2(60000 * 3);
  std::vector<double> w1(60000 * 3), w2(60000 * 3);
  omp_set_num_threads(1);
  SelectBest(
    flood.Ids.data(), flood.Weights.data(), 60000, 8, nullptr, 50, 3, ids1.data(), w1.data());
  omp_set_num_threads(2);
  SelectBest(
    flood.Ids.data(), flood.Weights.data(), 60000, 8, nullptr, 50, 3, ids2.data(), w2.data());
  EXPECT_EQ(ids1, ids2);
  EXPECT_EQ(w1, w2);
}

TEST(Filter, RejectsBadCoefficientsAndCount)
{
  const std::vector<std::int64_t> floodIds{ 0, 1 };
  const std::vector<double> floodWeights{ 1.0, 2.0 };
  std::vector<std::int64_t> ids(2);
  std::vector<double> weights(2);
  for (double bad : { 0.0, -1.0, std::nan("") })
  {
    const std::vector<double> coefficients{ 1.0, bad };
    try
    {
      SelectBest(floodIds.data(),
        floodWeights.data(),
        1,
        2,
        coefficients.data(),
        2,
        1,
        ids.data(),
        weights.data());
      FAIL() << "coefficient " << bad << " was accepted";
    }
    catch (const mgm::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("particle 1"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(
    SelectBest(
      floodIds.data(), floodWeights.data(), 1, 2, nullptr, 2, 0, ids.data(), weights.data()),
    mgm::Error);
}

TEST(Filter, ClustersAreNodesWithTheSameParticleSet)
{
  std::mt19937 rng(mgm::test::Seed(2012));
  const int width = 3;
  const std::size_t nodes = 2000;
  const Candidates flood = RandomFlood(nodes, width, 5, rng); // few particles: many equal sets
  std::vector<std::int64_t> clusters(nodes);
  const std::int64_t count = mgm::LabelClusters(flood.Ids.data(), nodes, width, clusters.data());
  // Reference: the set of each node, labelled by the sets' ascending order.
  std::vector<std::set<std::int64_t>> sets(nodes);
  for (std::size_t i = 0; i < nodes; ++i)
  {
    for (int k = 0; k < width; ++k)
    {
      if (flood.Ids[i * width + k] >= 0)
      {
        sets[i].insert(flood.Ids[i * width + k]);
      }
    }
  }
  std::vector<std::vector<std::int64_t>> seen;
  for (const auto& s : sets)
  {
    seen.emplace_back(s.begin(), s.end());
  }
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  for (std::size_t i = 0; i < nodes; ++i)
  {
    const std::vector<std::int64_t> s(sets[i].begin(), sets[i].end());
    const std::int64_t label = std::lower_bound(seen.begin(), seen.end(), s) - seen.begin();
    ASSERT_EQ(clusters[i], label) << "node " << i;
  }
  EXPECT_EQ(count, static_cast<std::int64_t>(seen.size()));
}

namespace
{
mgm::FilterInput OneNode(const std::vector<std::int64_t>& ids, const std::vector<double>& weights)
{
  mgm::FilterInput input;
  input.FloodIds = ids.data();
  input.FloodWeights = weights.data();
  input.NumberOfNodes = 1;
  input.FloodWidth = static_cast<int>(ids.size());
  input.NumberOfParticles = 10;
  return input;
}

std::vector<std::int64_t> Kept(const mgm::FilterInput& input,
  const mgm::FilterParameters& parameters)
{
  const int width = mgm::FilterWidth(input, parameters);
  std::vector<std::int64_t> ids(width);
  std::vector<double> weights(width);
  mgm::Select(input, parameters, ids.data(), weights.data());
  ids.erase(std::remove(ids.begin(), ids.end(), -1), ids.end());
  return ids;
}
} // namespace

TEST(Filter, IntervalRelativeAbsoluteAndAtLeast)
{
  const std::vector<std::int64_t> ids{ 4, 2, 7, 1, -1 };
  const std::vector<double> weights{ 1.0, 1.5, 2.2, 3.0, -1.0 };
  const auto input = OneNode(ids, weights);
  mgm::FilterParameters p;
  p.Mode = mgm::FilterMode::Interval;
  p.Low = 0.0;
  p.High = 0.6; // within 0.6 of the best (1.0)
  EXPECT_EQ(Kept(input, p), (std::vector<std::int64_t>{ 4, 2 }));
  p.Relative = false;
  p.Low = 1.2;
  p.High = 2.5; // absolute weights in [1.2, 2.5]
  EXPECT_EQ(Kept(input, p), (std::vector<std::int64_t>{ 2, 7 }));
  p.Mode = mgm::FilterMode::AtLeast;
  p.Relative = true;
  p.Low = 0.0;
  p.High = 0.0;
  p.Count = 3; // only the best is in the interval: completed to 3
  EXPECT_EQ(Kept(input, p), (std::vector<std::int64_t>{ 4, 2, 7 }));
  p.High = 10.0; // all four in the interval: at least 3 keeps all four
  EXPECT_EQ(Kept(input, p), (std::vector<std::int64_t>{ 4, 2, 7, 1 }));
  p.Low = 2.0;
  p.High = 1.0;
  EXPECT_THROW(Kept(input, p), mgm::Error);
}

TEST(Filter, NonPlanarSkipsCoplanarCandidates)
{
  // particles 0-3 lie in the plane z = 0, 4 is above it; 5 repeats 0; 6 is on the line 0-1
  const std::vector<double> rest{
    0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.3, 0.2, 1, 0, 0, 0, 2, 0, 0
  };
  const std::vector<std::int64_t> ids{ 0, 5, 6, 1, 2, 3, 4 };
  const std::vector<double> weights{ 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7 };
  auto input = OneNode(ids, weights);
  input.NumberOfParticles = 7;
  mgm::FilterParameters p;
  p.Mode = mgm::FilterMode::NonPlanar;
  p.RestParticles = rest.data();
  // 5 coincides with 0, 6 and 1 are collinear with 0 -> 0, 6, 2 ... 3 is coplanar -> 4
  EXPECT_EQ(Kept(input, p), (std::vector<std::int64_t>{ 0, 6, 2, 4 }));
  std::int64_t picked[4];
  EXPECT_EQ(mgm::PickNonPlanar(rest.data(), { 0, 1, 2, 3 }, picked), 3)
    << "4 coplanar points give 3";
}

TEST(Filter, NonPlanarSkipsNearlyDegenerateCandidates)
{
  // lattice points of spacing 10 written to 9 digits: 0, 2 and 3 lie on a diagonal but
  // rounding puts 2 5e-7 off it, so the exact predicates alone take 0, 1, 2, 3, whose
  // barycentric coordinates reach 1e8 (the mesh flew off to 7e7); 4 spans a good tetrahedron
  const std::vector<double> rest{ 15.5666924,
    957.312439,
    -2.69711685,
    15.5666924,
    957.312439,
    7.30288315,
    5.56669235,
    947.312439,
    -2.69711685,
    25.5666924,
    967.312439,
    -2.69711685,
    25.5666924,
    957.312439,
    -2.69711685 };
  std::int64_t picked[4];
  ASSERT_EQ(mgm::PickNonPlanar(rest.data(), { 0, 1, 2, 3, 4 }, picked), 4);
  EXPECT_EQ(
    std::vector<std::int64_t>(picked, picked + 4), (std::vector<std::int64_t>{ 0, 1, 2, 4 }));
  // three nearly collinear points: the third is refused, the next that spans is taken
  const std::vector<double> line{ 0, 0, 0, 1, 0, 0, 2, 1e-7, 0, 0, 1, 0, 0, 0, 1 };
  ASSERT_EQ(mgm::PickNonPlanar(line.data(), { 0, 1, 2, 3, 4 }, picked), 4);
  EXPECT_EQ(
    std::vector<std::int64_t>(picked, picked + 4), (std::vector<std::int64_t>{ 0, 1, 3, 4 }));
}

TEST(Filter, InsideVolumeKeepsTheAllowedParticles)
{
  const std::vector<std::int64_t> ids{ 3, 8, 1, 5 };
  const std::vector<double> weights{ 0.1, 0.2, 0.3, 0.4 };
  auto input = OneNode(ids, weights);
  const std::vector<std::int64_t> offsets{ 0, 2 }, allowed{ 1, 5 };
  mgm::FilterParameters p;
  p.Mode = mgm::FilterMode::InsideVolume;
  p.AllowedOffsets = offsets.data();
  p.Allowed = allowed.data();
  EXPECT_EQ(Kept(input, p), (std::vector<std::int64_t>{ 1, 5 }));
}

namespace
{
/// The scan the grid must agree with: least |x - p| c_p, ties the lower index.
void NearestByScan(const std::vector<double>& nodes,
  const std::vector<double>& particles,
  const std::vector<double>& coefficients,
  std::vector<std::int64_t>& ids,
  std::vector<double>& distances)
{
  const std::size_t n = nodes.size() / 3, m = particles.size() / 3;
  ids.assign(n, -1);
  distances.assign(n, std::numeric_limits<double>::infinity());
  for (std::size_t v = 0; v < n; ++v)
  {
    for (std::size_t p = 0; p < m; ++p)
    {
      const double d = std::sqrt(std::pow(nodes[3 * v] - particles[3 * p], 2) +
                                 std::pow(nodes[3 * v + 1] - particles[3 * p + 1], 2) +
                                 std::pow(nodes[3 * v + 2] - particles[3 * p + 2], 2));
      if (d < distances[v] || (d == distances[v] && static_cast<std::int64_t>(p) < ids[v]))
      {
        distances[v] = d;
        ids[v] = static_cast<std::int64_t>(p);
      }
    }
    distances[v] *= coefficients[ids[v]];
  }
}
} // namespace

TEST(Filter, NearestScaledParticlesAgreeWithAScanOnRandomLatticeAndFarNodes)
{
  std::mt19937 rng(mgm::test::Seed(4242));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const bool lattice : { false, true })
  {
    // particles: random, or a lattice (nodes at the lattice's midpoints: ties everywhere)
    std::vector<double> particles, nodes;
    if (lattice)
    {
      for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 7; ++j)
          for (int k = 0; k < 5; ++k)
            particles.insert(particles.end(), { 0.5 * i, 0.5 * j, 0.5 * k });
      for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 7; ++j)
          nodes.insert(nodes.end(), { 0.5 * i + 0.25, 0.5 * j + 0.25, 1.0 });
    }
    else
    {
      for (int p = 0; p < 600; ++p)
      {
        particles.insert(particles.end(), { unit(rng), 0.3 * unit(rng), 2.0 * unit(rng) });
      }
    }
    for (int v = 0; v < 2000; ++v) // inside, and far outside the particles' box
    {
      const double far = v % 5 == 0 ? 6.0 : 1.2;
      nodes.insert(nodes.end(), { far * unit(rng), far * unit(rng), far * unit(rng) });
    }
    const std::size_t n = nodes.size() / 3, m = particles.size() / 3;
    for (const double scale : { 1.0, 0.75 })
    {
      const std::vector<double> coefficients(m, scale);
      std::vector<std::int64_t> expectedIds, ids(n);
      std::vector<double> expected, distances(n);
      NearestByScan(nodes, particles, coefficients, expectedIds, expected);
      for (const int threads : { 1, 2 })
      {
        omp_set_num_threads(threads);
        mgm::NearestScaledParticles(
          nodes.data(), n, particles.data(), m, coefficients.data(), ids.data(), distances.data());
        EXPECT_EQ(ids, expectedIds)
          << (lattice ? "lattice" : "random") << ", scale " << scale << ", threads " << threads;
        for (std::size_t v = 0; v < n; ++v)
        {
          ASSERT_NEAR(distances[v], expected[v], 1e-12 * (1.0 + expected[v])) << "node " << v;
        }
      }
    }
    // influences that differ: by scaled distance (a scan)
    std::vector<double> coefficients(m);
    for (double& c : coefficients)
    {
      c = 0.5 + 0.5 * (unit(rng) + 1.0);
    }
    std::vector<std::int64_t> expectedIds, ids(n);
    std::vector<double> expected, distances(n);
    mgm::NearestScaledParticles(
      nodes.data(), n, particles.data(), m, coefficients.data(), ids.data(), distances.data());
    std::vector<double> scaled(n, std::numeric_limits<double>::infinity());
    expectedIds.assign(n, -1);
    for (std::size_t v = 0; v < n; ++v)
    {
      for (std::size_t p = 0; p < m; ++p)
      {
        const double d = mgm::Distance(&nodes[3 * v], &particles[3 * p]) * coefficients[p];
        if (d < scaled[v])
        {
          scaled[v] = d;
          expectedIds[v] = static_cast<std::int64_t>(p);
        }
      }
    }
    EXPECT_EQ(ids, expectedIds);
  }
  omp_set_num_threads(omp_get_num_procs());
}
