// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMTopologicalFlood.h
 * @brief Dijkstra flood over the cell graph from every particle's roots (paper 4.1.1).
 *
 * Every particle floods the graph from its roots; the weight of a (node, particle) pair
 * is the minimal path weight (the root's own weight plus the arcs' and the entered nodes'
 * weights). Only the K best particles of each node are kept (early termination, 4.1.2):
 * the particles flood one after the other over shared K-best lists, and a flood stops at
 * a node already holding K particles at least as good (the triangle inequality shows it
 * would enter no list beyond). The result is exactly the K smallest weights of each node
 * (ties: lower particle index) and does not depend on threads.
 */
#ifndef MGMTopologicalFlood_h
#define MGMTopologicalFlood_h

#include "MGMCellGraph.h"
#include "MGMGeometricFlood.h" // FloodParameters

#include <cstdint>
#include <functional>
#include <vector>

namespace mgm
{
struct FloodRoot
{
  std::int64_t Node;
  double
    Weight; ///< the path weight at the root (0 topologically; the particle's distance for hybrid)
};

/// Arc and node weights of a flood; empty vectors mean 1 per arc and 0 per node.
struct FloodCosts
{
  std::vector<double> Arcs;  ///< per directed arc, aligned with Graph::Targets
  std::vector<double> Nodes; ///< added when a path enters the node
};

/**
 * Flood from roots[p] for every particle p; write ids/weights as GeometricFlood does
 * (K per node, ascending, -1 padded; ids are particle indices). `progress` (optional) is
 * called with the share of the work done, about every 2 % (it may throw to stop).
 */
void TopologicalFlood(const Graph& graph,
  const FloodCosts& costs,
  const std::vector<std::vector<FloodRoot>>& roots,
  const FloodParameters& parameters,
  std::int64_t* ids,
  double* weights,
  const std::function<void(double)>& progress = nullptr);

/// The whole weight field of one particle (no K limit): +infinity where unreached.
std::vector<double> SingleParticleFlood(const Graph& graph,
  const FloodCosts& costs,
  const std::vector<FloodRoot>& roots);

/// Hybrid arc weights: the Euclidean length of every directed arc between node positions.
std::vector<double> ArcLengths(const Graph& graph, const double* nodePositions);

/// Arc weights from a value per node: the mean of the two nodes' values.
std::vector<double> ArcMeans(const Graph& graph, const double* nodeValues);
} // namespace mgm

#endif
