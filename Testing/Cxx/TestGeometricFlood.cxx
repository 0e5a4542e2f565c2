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
