// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTopologicalFlood.h"

#include "MGMGeometry.h"

#include "MGMError.h"

#include <algorithm>
#include <cmath>
#include <functional>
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

namespace
{
/// The share of a flood's work done, told to `report` about every 2 % (nothing without
/// one; it may throw to stop the flood, which runs serially).
class Progress
{
public:
  Progress(const std::function<void(double)>& report, std::size_t total)
    : Report(report)
    , Total(std::max<std::size_t>(total, 1))
  {
  }
  void Done(std::size_t done)
  {
    if (this->Report && done >= this->Next)
    {
      this->Report(std::min(1.0, static_cast<double>(done) / static_cast<double>(this->Total)));
      this->Next = done + this->Total / 50 + 1;
    }
  }

private:
  const std::function<void(double)>& Report;
  std::size_t Total, Next = 0;
};

/// Few particles (K or fewer: each reaches every node it can): one flood after the other.
void FloodOneByOne(const Graph& graph,
  const FloodCosts& costs,
  const std::vector<std::vector<FloodRoot>>& roots,
  int K,
  double cutoff,
  std::vector<int>& count,
  std::int64_t* ids,
  double* weights,
  Progress& progress)
{
  const std::size_t n = graph.NumberOfNodes();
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
    progress.Done(p);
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

} // namespace

void TopologicalFlood(const Graph& graph,
  const FloodCosts& costs,
  const std::vector<std::vector<FloodRoot>>& roots,
  const FloodParameters& parameters,
  std::int64_t* ids,
  double* weights,
  const std::function<void(double)>& report)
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

  if (roots.size() <= static_cast<std::size_t>(K))
  {
    Progress progress(report, roots.size());
    FloodOneByOne(graph, costs, roots, K, cutoff, count, ids, weights, progress);
    return;
  }
  // More particles than K: all flood at once, labels (weight, particle, node) taken in
  // that order (one by one, a motion numbered along the mesh would let each new particle
  // win, and flood, much of it). A node keeps the first K distinct particles that reach
  // it, which are its K best (ties: lower index), and passes on only those (a particle not
  // among a node's K best is not among them beyond it either: the K better ones reach
  // beyond by the same arcs). So each node is entered at most K times, whatever the
  // particles' number or order.
  // (the share of the K-best lists' entries filled: n K at most)
  Progress progress(report, n * static_cast<std::size_t>(K));
  std::size_t filled = 0;
  auto holds = [&](std::int64_t v, std::int64_t p)
  {
    const std::int64_t* list = ids + v * K;
    return std::find(list, list + count[v], p) != list + count[v];
  };
  auto keep = [&](std::int64_t v, std::int64_t p, double w)
  {
    if (count[v] == K || holds(v, p))
    {
      return false;
    }
    ids[v * K + count[v]] = p;
    weights[v * K + count[v]] = w;
    ++count[v];
    progress.Done(++filled);
    return true;
  };
  // Unit arcs and whole root weights (the topological metric): the weights are whole
  // numbers, and buckets of equal weight, each in particle order, replace the heap.
  bool unit = costs.Arcs.empty() && costs.Nodes.empty();
  for (const auto& particleRoots : roots)
  {
    for (const FloodRoot& r : particleRoots)
    {
      unit = unit && r.Weight >= 0.0 && r.Weight == std::floor(r.Weight) && r.Weight < 1e9;
    }
  }
  if (unit)
  {
    using Entry = std::pair<std::int64_t, std::int64_t>; // (particle, node)
    std::vector<std::vector<Entry>> buckets;
    for (std::size_t p = 0; p < roots.size(); ++p)
    {
      for (const FloodRoot& r : roots[p])
      {
        if (r.Weight <= cutoff)
        {
          const auto b = static_cast<std::size_t>(r.Weight);
          buckets.resize(std::max(buckets.size(), b + 1));
          buckets[b].emplace_back(static_cast<std::int64_t>(p), r.Node);
        }
      }
    }
    std::vector<Entry> bucket;
    // (particle, bucket) that last queued each node: a particle queues a node once per weight
    std::vector<std::pair<std::int64_t, std::size_t>> queued(n, { -1, 0 });
    auto byParticle = [](const Entry& x, const Entry& y) { return x.first < y.first; };
    for (std::size_t b = 0; b < buckets.size(); ++b)
    {
      bucket.swap(buckets[b]);
      // the arrivals come in particle order (the bucket before was); roots of this weight
      // may not: then sort, keeping each particle's entries in their order
      if (!std::is_sorted(bucket.begin(), bucket.end(), byParticle))
      {
        std::stable_sort(bucket.begin(), bucket.end(), byParticle);
      }
      const double w = static_cast<double>(b);
      const bool onward = w + 1.0 <= cutoff;
      for (const auto& [p, v] : bucket)
      {
        if (!keep(v, p, w) || !onward)
        {
          continue;
        }
        for (std::int64_t a = graph.Offsets[v]; a < graph.Offsets[v + 1]; ++a)
        {
          const std::int64_t t = graph.Targets[a];
          if (count[t] < K && queued[t] != std::make_pair(p, b + 1) && !holds(t, p))
          {
            queued[t] = { p, b + 1 };
            buckets.resize(std::max(buckets.size(), b + 2));
            buckets[b + 1].emplace_back(p, t);
          }
        }
      }
      bucket.clear();
      std::vector<Entry>().swap(buckets[b]);
    }
    return;
  }
  using Label = std::tuple<double, std::int64_t, std::int64_t>; // (weight, particle, node)
  std::priority_queue<Label, std::vector<Label>, std::greater<Label>> queue;
  for (std::size_t p = 0; p < roots.size(); ++p)
  {
    for (const FloodRoot& r : roots[p])
    {
      if (r.Weight <= cutoff)
      {
        queue.emplace(r.Weight, static_cast<std::int64_t>(p), r.Node);
      }
    }
  }
  while (!queue.empty())
  {
    const auto [w, p, v] = queue.top();
    queue.pop();
    if (!keep(v, p, w))
    {
      continue;
    }
    for (std::int64_t a = graph.Offsets[v]; a < graph.Offsets[v + 1]; ++a)
    {
      const std::int64_t t = graph.Targets[a];
      const double weight = w + ArcCost(costs, a, t);
      if (weight <= cutoff && count[t] < K && !holds(t, p))
      {
        queue.emplace(weight, p, t);
      }
    }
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
