// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMGeometricFlood.h
 * @brief Geometric weighting of (node, particle) pairs, paper section 4.1.1.
 *
 * The weight of the pair (C_i, P_j) is the Euclidean distance between the node's position
 * and the particle's rest position. Only the K best particles of each node are kept
 * (early termination, section 4.1.2), in ascending weight; ties are broken by the lower
 * particle index so the result never depends on the number of threads.
 */
#ifndef MGMGeometricFlood_h
#define MGMGeometricFlood_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace mgm
{
struct FloodParameters
{
  int MaximumNumberOfParticles = 8; ///< K, the number of best particles kept per node (>= 1)
  double Cutoff = -1.0;             ///< weights above it are dropped; < 0 means no cut-off
};

/// Throws mgm::Error unless K >= 1 (every flood checks its parameters with it).
void CheckFloodParameters(const FloodParameters& parameters);

/**
 * For each of the `numberOfNodes` nodes (xyz interleaved in `nodes`), write the indices
 * of its K nearest particles (xyz interleaved in `particles`) to `ids[node*K + k]` and the
 * distances to `weights[node*K + k]`, ascending. Entries past the last kept particle are
 * padded with id -1 and weight -1. Throws mgm::Error on K < 1. `progress` (optional) is
 * called with the share of nodes done, about 20 times, outside the parallel loops (it may
 * throw to stop the flood).
 */
void GeometricFlood(const double* nodes,
  std::size_t numberOfNodes,
  const double* particles,
  std::size_t numberOfParticles,
  const FloodParameters& parameters,
  std::int64_t* ids,
  double* weights,
  const std::function<void(double)>& progress = nullptr);
/**
 * The `k` points of `points` (xyz interleaved, `numberOfPoints` of them) nearest to `x`, by
 * a scan of all: ascending Distance, equally near ones first in x, y, z order, then by
 * index. Where a locator would cost more to build than the scan (a few queries), the roots
 * of the floods are found so; the order is the one the locator's roots are ranked in.
 */
std::vector<std::int64_t> NearestPointsByScan(const double* points,
  std::size_t numberOfPoints,
  const double x[3],
  std::size_t k);
} // namespace mgm

#endif
