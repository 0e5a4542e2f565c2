// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTopologicalFlood.h"

#include "MGMGeometry.h"

#include "MGMError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <tuple>

namespace mgm
{
namespace
{
struct Label
{
  double Weight;
  std::int64_t Particle;
  std::int64_t Node;
  bool operator>(const Label& o) const
  {
    return std::tie(Weight, Particle, Node) > std::tie(o.Weight, o.Particle, o.Node);
  }
};
using MinQueue = std::priority_queue<Label, std::vector<Label>, std::greater<Label>>;

double ArcCost(const FloodCosts& costs, std::int64_t arc, std::int64_t target)
{
  return (costs.Arcs.empty() ? 1.0 : costs.Arcs[arc]) +
         (costs.Nodes.empty() ? 0.0 : costs.Nodes[target]);
}

void CheckCosts(const Graph& graph, const FloodCosts& costs)
{
  if (!costs.Arcs.empty() && costs.Arcs.size() != graph.NumberOfArcs())
  {
    throw Error("internal: arc weights do not match the graph");
  }
  for (double w : costs.Arcs)
  {
    if (!(w >= 0.0) || !std::isfinite(w))
    {
      throw Error("an arc weight is " + std::to_string(w) +
                  ": Dijkstra's flood needs finite weights >= 0; check the arc weight array.");
    }
  }
  for (double w : costs.Nodes)
  {
    if (!(w >= 0.0) || !std::isfinite(w))
    {
      throw Error("a node weight is " + std::to_string(w) +
                  ": Dijkstra's flood needs finite weights >= 0; check the node weight array.");
    }
  }
}
} // namespace

void TopologicalFlood(const Graph& graph,
  const FloodCosts& costs,
  const std::vector<std::vector<FloodRoot>>& roots,
  const FloodParameters& parameters,
  std::int64_t* ids,
  double* weights)
{
  CheckFloodParameters(parameters);
  const int K = parameters.MaximumNumberOfParticles;
  CheckCosts(graph, costs);
  const double cutoff =
    parameters.Cutoff >= 0.0 ? parameters.Cutoff : std::numeric_limits<double>::infinity();
  const std::size_t n = graph.NumberOfNodes();
  std::vector<int> count(n, 0);
  std::fill(ids, ids + n * K, -1);
  std::fill(weights, weights + n * K, -1.0);

  // One Dijkstra per particle, in index order, over shared K-best lists. Particle p stops
  // at a node whose list is full with weights <= its own: by the triangle inequality those
  // K particles are at least as good as p everywhere beyond, and rank first on ties (their
  // indices are lower), so the lists are exactly the K best of all particles.
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(n, infinity);
  std::vector<std::int64_t> touched;
  using Item = std::pair<double, std::int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  // Unit arcs and equal root weights (the topological metric): breadth-first order is
  // Dijkstra's order, so a plain queue replaces the heap.
  const bool unit = costs.Arcs.empty() && costs.Nodes.empty();
  std::vector<std::int64_t> layer;
  auto settle = [&](std::size_t p, double d, std::int64_t v)
  {
    std::int64_t* nodeIds = ids + v * K;
    double* nodeWeights = weights + v * K;
    if (count[v] == K && nodeWeights[K - 1] <= d)
    {
      return false; // pruned: K particles are at least as good here and beyond
    }
    int slot = count[v] < K ? count[v]++ : K - 1; // insert after equal weights (lower indices)
    while (slot > 0 && nodeWeights[slot - 1] > d)
    {
      nodeWeights[slot] = nodeWeights[slot - 1];
      nodeIds[slot] = nodeIds[slot - 1];
      --slot;
    }
    nodeWeights[slot] = d;
    nodeIds[slot] = static_cast<std::int64_t>(p);
    return true;
  };
  for (std::size_t p = 0; p < roots.size(); ++p)
  {
    const bool breadthFirst =
      unit && std::all_of(roots[p].begin(),
                roots[p].end(),
                [&](const FloodRoot& r) { return r.Weight == roots[p].front().Weight; });
    if (breadthFirst && !roots[p].empty() && roots[p].front().Weight <= cutoff)
    {
      layer.clear();
      for (const FloodRoot& root : roots[p])
      {
        if (distance[root.Node] == infinity)
        {
          distance[root.Node] = root.Weight;
          touched.push_back(root.Node);
          layer.push_back(root.Node);
        }
      }
      for (std::size_t head = 0; head < layer.size(); ++head)
      {
        const std::int64_t v = layer[head];
        const double d = distance[v];
        if (!settle(p, d, v) || d + 1.0 > cutoff)
        {
          continue;
        }
        for (std::int64_t a = graph.Offsets[v]; a < graph.Offsets[v + 1]; ++a)
        {
          const std::int64_t w = graph.Targets[a];
          if (distance[w] == infinity)
          {
            distance[w] = d + 1.0;
            touched.push_back(w);
            layer.push_back(w);
          }
        }
      }
    }
    for (const FloodRoot& root : breadthFirst ? std::vector<FloodRoot>() : roots[p])
    {
      if (root.Weight <= cutoff && root.Weight < distance[root.Node])
      {
        if (distance[root.Node] == infinity)
        {
          touched.push_back(root.Node);
        }
        distance[root.Node] = root.Weight;
        queue.push({ root.Weight, root.Node });
      }
    }
    while (!queue.empty())
    {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > distance[v])
      {
        continue; // a stale entry
      }
      if (!settle(p, d, v))
      {
        continue;
      }
      for (std::int64_t a = graph.Offsets[v]; a < graph.Offsets[v + 1]; ++a)
      {
        const std::int64_t w = graph.Targets[a];
        const double weight = d + ArcCost(costs, a, w);
        if (weight < distance[w] && weight <= cutoff)
        {
          if (distance[w] == infinity)
          {
            touched.push_back(w);
          }
          distance[w] = weight;
          queue.push({ weight, w });
        }
      }
    }
    for (std::int64_t v : touched)
    {
      distance[v] = infinity;
    }
    touched.clear();
  }
}

std::vector<double> SingleParticleFlood(const Graph& graph,
  const FloodCosts& costs,
  const std::vector<FloodRoot>& roots)
{
  CheckCosts(graph, costs);
  std::vector<double> distance(graph.NumberOfNodes(), std::numeric_limits<double>::infinity());
  MinQueue queue;
  for (const FloodRoot& root : roots)
  {
    if (root.Weight < distance[root.Node])
    {
      distance[root.Node] = root.Weight;
      queue.push({ root.Weight, 0, root.Node });
    }
  }
  while (!queue.empty())
  {
    const Label label = queue.top();
    queue.pop();
    if (label.Weight > distance[label.Node])
    {
      continue;
    }
    for (std::int64_t a = graph.Offsets[label.Node]; a < graph.Offsets[label.Node + 1]; ++a)
    {
      const std::int64_t w = graph.Targets[a];
      const double weight = label.Weight + ArcCost(costs, a, w);
      if (weight < distance[w])
      {
        distance[w] = weight;
        queue.push({ weight, 0, w });
      }
    }
  }
  return distance;
}

std::vector<double> ArcLengths(const Graph& graph, const double* nodePositions)
{
  std::vector<double> lengths(graph.NumberOfArcs());
  const std::int64_t n = static_cast<std::int64_t>(graph.NumberOfNodes());
#pragma omp parallel for schedule(static) if (n > mgm::ParallelThreshold)
  for (std::int64_t v = 0; v < n; ++v)
  {
    const double* x = nodePositions + 3 * v;
    for (std::int64_t a = graph.Offsets[v]; a < graph.Offsets[v + 1]; ++a)
    {
      const double* y = nodePositions + 3 * graph.Targets[a];
      lengths[a] = Distance(x, y);
    }
  }
  return lengths;
}

std::vector<double> ArcMeans(const Graph& graph, const double* nodeValues)
{
  std::vector<double> means(graph.NumberOfArcs());
  const std::int64_t n = static_cast<std::int64_t>(graph.NumberOfNodes());
#pragma omp parallel for schedule(static) if (n > mgm::ParallelThreshold)
  for (std::int64_t v = 0; v < n; ++v)
  {
    for (std::int64_t a = graph.Offsets[v]; a < graph.Offsets[v + 1]; ++a)
    {
      means[a] = 0.5 * (nodeValues[v] + nodeValues[graph.Targets[a]]);
    }
  }
  return means;
}
} // namespace mgm
