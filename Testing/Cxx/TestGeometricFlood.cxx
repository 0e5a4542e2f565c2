// SPDX-License-Identifier: GPL-3.0-or-later
// Geometric weighting (paper 4.1.1) against a brute-force reference written here.
#include "MGMError.h"
#include "MGMGeometricFlood.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace
{
using mgm::test::RandomPoints;

/// All particles of each node sorted by (distance, index), the first K kept.
void BruteForce(const std::vector<double>& nodes,
  const std::vector<double>& particles,
  int K,
  double cutoff,
  std::vector<std::int64_t>& ids,
  std::vector<double>& weights)
{
  const std::size_t n = nodes.size() / 3, p = particles.size() / 3;
  ids.assign(n * K, -1);
  weights.assign(n * K, -1.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::vector<std::pair<double, std::int64_t>> all;
    for (std::size_t j = 0; j < p; ++j)
    {
      const double d = std::sqrt(std::pow(nodes[3 * i] - particles[3 * j], 2) +
                                 std::pow(nodes[3 * i + 1] - particles[3 * j + 1], 2) +
                                 std::pow(nodes[3 * i + 2] - particles[3 * j + 2], 2));
      if (cutoff < 0 || d <= cutoff)
      {
        all.emplace_back(d, static_cast<std::int64_t>(j));
      }
    }
    std::sort(all.begin(), all.end());
    for (std::size_t k = 0; k < std::min<std::size_t>(K, all.size()); ++k)
    {
      ids[i * K + k] = all[k].second;
      weights[i * K + k] = all[k].first;
    }
  }
}

void Flood(const std::vector<double>& nodes,
  const std::vector<double>& particles,
  int K,
  double cutoff,
  std::vector<std::int64_t>& ids,
  std::vector<double>& weights)
{
  ids.assign(nodes.size() / 3 * K, 0);
  weights.assign(nodes.size() / 3 * K, 0.0);
  mgm::FloodParameters parameters;
  parameters.MaximumNumberOfParticles = K;
  parameters.Cutoff = cutoff;
  mgm::GeometricFlood(nodes.data(),
    nodes.size() / 3,
    particles.data(),
    particles.size() / 3,
    parameters,
    ids.data(),
    weights.data());
}
} // namespace

TEST(GeometricFlood, MatchesBruteForce)
{
  std::mt19937 rng(mgm::test::Seed(20121));
  const auto nodes = RandomPoints(2000, rng);
  const auto particles = RandomPoints(60, rng);
  for (int K : { 1, 4, 8 })
  {
    std::vector<std::int64_t> ids, expectedIds;
    std::vector<double> weights, expectedWeights;
    Flood(nodes, particles, K, -1.0, ids, weights);
    BruteForce(nodes, particles, K, -1.0, expectedIds, expectedWeights);
    ASSERT_EQ(ids, expectedIds) << "K = " << K;
    for (std::size_t i = 0; i < weights.size(); ++i)
    {
      ASSERT_NEAR(weights[i], expectedWeights[i], 1e-15) << "entry " << i << ", K = " << K;
    }
  }
}

TEST(GeometricFlood, CutoffAndPadding)
{
  std::mt19937 rng(mgm::test::Seed(77));
  const auto nodes = RandomPoints(500, rng);
  const auto particles = RandomPoints(5, rng);
  std::vector<std::int64_t> ids, expectedIds;
  std::vector<double> weights, expectedWeights;
  Flood(nodes, particles, 8, 0.7, ids, weights); // K above the particle count: padded
  BruteForce(nodes, particles, 8, 0.7, expectedIds, expectedWeights);
  EXPECT_EQ(ids, expectedIds);
  for (std::size_t i = 0; i < weights.size(); ++i)
  {
    EXPECT_LE(weights[i], 0.7);
    EXPECT_EQ(ids[i] < 0, weights[i] == -1.0);
  }
  EXPECT_NE(std::find(ids.begin(), ids.end(), -1), ids.end());
}

TEST(GeometricFlood, TiesKeepTheLowerIndex)
{
  const std::vector<double> nodes{ 0, 0, 0 };
  const std::vector<double> particles{ 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0 };
  std::vector<std::int64_t> ids;
  std::vector<double> weights;
  Flood(nodes, particles, 2, -1.0, ids, weights);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{ 0, 1 }));
}

TEST(GeometricFlood, SameResultOnOneAndTwoThreads)
{
  std::mt19937 rng(mgm::test::Seed(4242));
  const auto nodes = RandomPoints(20000, rng);
  const auto particles = RandomPoints(100, rng);
  std::vector<std::int64_t> ids1, ids2;
  std::vector<double> weights1, weights2;
  omp_set_num_threads(1);
  Flood(nodes, particles, 6, -1.0, ids1, weights1);
  omp_set_num_threads(2);
  Flood(nodes, particles, 6, -1.0, ids2, weights2);
  EXPECT_EQ(ids1, ids2);
  EXPECT_EQ(weights1, weights2);
}

TEST(GeometricFlood, RejectsZeroK)
{
  std::vector<std::int64_t> ids;
  std::vector<double> weights;
  try
  {
    Flood({ 0, 0, 0 }, { 1, 1, 1 }, 0, -1.0, ids, weights);
    FAIL() << "K = 0 was accepted";
  }
  catch (const mgm::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("MaximumNumberOfParticles is 0"), std::string::npos)
      << e.what();
  }
}

TEST(GeometricFlood, NearestPointsByScanRanksAsTheRootsAre)
{
  // a lattice (many equally near points: first in x, y, z order), a repeated point (then
  // by index) and random points, against a full sort written here
  std::vector<double> points;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        points.insert(points.end(), { double(i), double(j), double(k) });
  points.insert(points.end(), { 1.0, 1.0, 1.0 });
  std::mt19937 rng(mgm::test::Seed(4400));
  const std::vector<double> random = RandomPoints(200, rng, -1.0, 3.0);
  points.insert(points.end(), random.begin(), random.end());
  const std::size_t n = points.size() / 3;
  auto reference = [&](const double* x, std::size_t k)
  {
    std::vector<std::int64_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
      order[i] = static_cast<std::int64_t>(i);
    auto distance = [&](std::int64_t i)
    {
      return std::sqrt(std::pow(points[3 * i] - x[0], 2) + std::pow(points[3 * i + 1] - x[1], 2) +
                       std::pow(points[3 * i + 2] - x[2], 2));
    };
    std::stable_sort(order.begin(),
      order.end(),
      [&](std::int64_t a, std::int64_t b)
      {
        const double da = distance(a), db = distance(b);
        if (da != db)
          return da < db;
        return std::lexicographical_compare(
          &points[3 * a], &points[3 * a] + 3, &points[3 * b], &points[3 * b] + 3);
      });
    order.resize(std::min(k, n));
    return order;
  };
  const double queries[][3] = {
    { 1.0, 1.0, 1.0 }, { 0.5, 0.5, 0.5 }, { 1.5, 0.5, 2.5 }, { -4.0, 1.0, 1.0 }, { 0.3, 2.9, 1.7 }
  };
  for (const auto& x : queries)
  {
    for (std::size_t k : { 0, 1, 2, 4, 9, 27, 300 })
    {
      EXPECT_EQ(mgm::NearestPointsByScan(points.data(), n, x, k), reference(x, k))
        << "x = (" << x[0] << ", " << x[1] << ", " << x[2] << "), k = " << k;
    }
  }
  // the repeated point: the lattice's centre (index 13) before its copy (27)
  const std::vector<std::int64_t> centre =
    mgm::NearestPointsByScan(points.data(), n, queries[0], 2);
  EXPECT_EQ(centre, (std::vector<std::int64_t>{ 13, 27 }));
}
