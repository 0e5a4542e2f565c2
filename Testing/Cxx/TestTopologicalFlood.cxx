// SPDX-License-Identifier: GPL-3.0-or-later
// The K-best topological flood against one plain Dijkstra per particle written here.
#include "MGMError.h"
#include "MGMTestUtilities.h"
#include "MGMTopologicalFlood.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <queue>

namespace
{
/// A random connected graph: a path through all nodes plus random chords.
mgm::Graph RandomGraph(std::size_t n, std::size_t chords, std::mt19937& rng)
{
  std::vector<std::vector<std::int64_t>> rows(n);
  auto link = [&](std::int64_t a, std::int64_t b)
  {
    if (a != b && std::find(rows[a].begin(), rows[a].end(), b) == rows[a].end())
    {
      rows[a].push_back(b);
      rows[b].push_back(a);
    }
  };
  for (std::size_t v = 1; v < n; ++v)
    link(static_cast<std::int64_t>(v - 1), static_cast<std::int64_t>(v));
  std::uniform_int_distribution<std::int64_t> pick(0, static_cast<std::int64_t>(n) - 1);
  for (std::size_t c = 0; c < chords; ++c)
    link(pick(rng), pick(rng));
  mgm::Graph g;
  for (auto& row : rows)
  {
    std::sort(row.begin(), row.end());
    g.Targets.insert(g.Targets.end(), row.begin(), row.end());
    g.Offsets.push_back(static_cast<std::int64_t>(g.Targets.size()));
  }
  return g;
}

/// Textbook Dijkstra (lazy deletion), arc costs as in FloodCosts.
std::vector<double> Dijkstra(const mgm::Graph& g,
  const mgm::FloodCosts& costs,
  const std::vector<mgm::FloodRoot>& roots)
{
  std::vector<double> d(g.NumberOfNodes(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (const auto& r : roots)
    if (r.Weight < d[r.Node])
      q.push({ d[r.Node] = r.Weight, r.Node });
  while (!q.empty())
  {
    auto [w, v] = q.top();
    q.pop();
    if (w > d[v])
      continue;
    for (std::int64_t a = g.Offsets[v]; a < g.Offsets[v + 1]; ++a)
    {
      const std::int64_t t = g.Targets[a];
      const double nw = w + ((costs.Arcs.empty() ? 1.0 : costs.Arcs[a]) +
                              (costs.Nodes.empty() ? 0.0 : costs.Nodes[t]));
      if (nw < d[t])
        q.push({ d[t] = nw, t });
    }
  }
  return d;
}

void CheckAgainstDijkstra(const mgm::Graph& g,
  const mgm::FloodCosts& costs,
  const std::vector<std::vector<mgm::FloodRoot>>& roots,
  int K,
  double cutoff)
{
  const std::size_t n = g.NumberOfNodes();
  std::vector<std::int64_t> ids(n * K);
  std::vector<double> weights(n * K);
  mgm::FloodParameters parameters;
  parameters.MaximumNumberOfParticles = K;
  parameters.Cutoff = cutoff;
  mgm::TopologicalFlood(g, costs, roots, parameters, ids.data(), weights.data());
  std::vector<std::vector<double>> fields;
  for (const auto& r : roots)
    fields.push_back(Dijkstra(g, costs, r));
  for (std::size_t v = 0; v < n; ++v)
  {
    std::vector<std::pair<double, std::int64_t>> all;
    for (std::size_t p = 0; p < roots.size(); ++p)
      if (fields[p][v] < std::numeric_limits<double>::infinity() &&
          (cutoff < 0 || fields[p][v] <= cutoff))
        all.emplace_back(fields[p][v], static_cast<std::int64_t>(p));
    std::sort(all.begin(), all.end());
    for (int k = 0; k < K; ++k)
    {
      const bool present = static_cast<std::size_t>(k) < all.size();
      ASSERT_EQ(ids[v * K + k], present ? all[k].second : -1) << "node " << v << " rank " << k;
      ASSERT_NEAR(weights[v * K + k], present ? all[k].first : -1.0, 1e-12)
        << "node " << v << " rank " << k;
    }
  }
}

std::vector<std::vector<mgm::FloodRoot>> RandomRoots(std::size_t particles,
  std::size_t n,
  int perParticle,
  bool weighted,
  std::mt19937& rng)
{
  std::uniform_int_distribution<std::int64_t> node(0, static_cast<std::int64_t>(n) - 1);
  std::uniform_real_distribution<double> w(0.0, 0.5);
  std::vector<std::vector<mgm::FloodRoot>> roots(particles);
  for (auto& r : roots)
    for (int i = 0; i < perParticle; ++i)
      r.push_back({ node(rng), weighted ? w(rng) : 0.0 });
  return roots;
}
} // namespace

TEST(TopologicalFlood, UnitArcsMatchDijkstra)
{
  std::mt19937 rng(mgm::test::Seed(1111));
  const mgm::Graph g = RandomGraph(3000, 4000, rng);
  for (int K : { 1, 3, 8 })
    CheckAgainstDijkstra(g, {}, RandomRoots(12, 3000, 1, false, rng), K, -1.0);
}

TEST(TopologicalFlood, WeightedArcsNodesRootsAndCutoffMatchDijkstra)
{
  std::mt19937 rng(mgm::test::Seed(2222));
  const mgm::Graph g = RandomGraph(2000, 3000, rng);
  std::uniform_real_distribution<double> w(0.1, 2.0);
  mgm::FloodCosts costs;
  std::vector<double> positions(3 * 2000);
  for (double& x : positions)
    x = w(rng);
  costs.Arcs = mgm::ArcLengths(g, positions.data());
  costs.Nodes.resize(2000);
  for (double& x : costs.Nodes)
    x = w(rng) * 0.1;
  const auto roots = RandomRoots(20, 2000, 3, true, rng);
  CheckAgainstDijkstra(g, costs, roots, 5, -1.0);
  CheckAgainstDijkstra(g, costs, roots, 5, 2.5);
}

TEST(TopologicalFlood, SingleParticleFieldIsDijkstra)
{
  std::mt19937 rng(mgm::test::Seed(3333));
  const mgm::Graph g = RandomGraph(1000, 1500, rng);
  const auto roots = RandomRoots(1, 1000, 2, false, rng);
  EXPECT_EQ(mgm::SingleParticleFlood(g, {}, roots[0]), Dijkstra(g, {}, roots[0]));
}

TEST(TopologicalFlood, ArcMeansAndRejectedWeights)
{
  mgm::Graph g;
  g.Offsets = { 0, 1, 2 };
  g.Targets = { 1, 0 };
  const double values[2] = { 1.0, 3.0 };
  EXPECT_EQ(mgm::ArcMeans(g, values), (std::vector<double>{ 2.0, 2.0 }));
  mgm::FloodCosts costs;
  costs.Arcs = { -1.0, -1.0 };
  std::vector<std::int64_t> ids(2);
  std::vector<double> weights(2);
  EXPECT_THROW(mgm::TopologicalFlood(g, costs, { { { 0, 0.0 } } }, {}, ids.data(), weights.data()),
    mgm::Error);
  mgm::FloodParameters zero;
  zero.MaximumNumberOfParticles = 0;
  EXPECT_THROW(
    mgm::TopologicalFlood(g, {}, { { { 0, 0.0 } } }, zero, ids.data(), weights.data()), mgm::Error);
}
