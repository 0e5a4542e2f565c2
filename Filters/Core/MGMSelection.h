// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMSelection.h
 * @brief Filtering of the weighted (node, particle) pairs, paper section 4.1.2.
 *
 * The weights of the flood are first multiplied by each particle's coefficient (the
 * paper's per-particle influence, Figure 3), then a subset of the particles is kept for
 * every node. Clusters are the sets of nodes that keep the same set of particles
 * (section 5), which Shape-Matching and RBF compute once.
 */
#ifndef MGMSelection_h
#define MGMSelection_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mgm
{
/**
 * Keep, for each node, the `count` particles of smallest weight × coefficient among the
 * `floodWidth` candidates of the flood (ids -1 are absent candidates). `coefficients` is
 * indexed by particle index and may be null (all 1). Output `count` entries per node,
 * ascending by scaled weight (ties: lower particle index), padded with -1.
 * "Nearest" is count = 1. Throws mgm::Error on count < 1 or a coefficient <= 0 / NaN.
 */
void SelectBest(const std::int64_t* floodIds,
  const double* floodWeights,
  std::size_t numberOfNodes,
  int floodWidth,
  const double* coefficients,
  std::size_t numberOfParticles,
  int count,
  std::int64_t* ids,
  double* weights);

/**
 * Cluster id of each node: nodes whose kept particle sets are equal (as sets) share an id.
 * Ids are numbered in order of first appearance, so they are deterministic.
 * Returns the number of clusters.
 */
std::int64_t LabelClusters(const std::int64_t* ids,
  std::size_t numberOfNodes,
  int width,
  std::int64_t* clusters);
} // namespace mgm

#endif
