// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMFilter.h
 * @brief Filtering of the weighted (node, particle) pairs, paper section 4.1.2.
 *
 * The weights of the flood are first multiplied by each particle's coefficient (the
 * paper's per-particle influence, Figure 3), then a subset of each node's candidates is
 * kept, by one of the rules of Table 1. Clusters are the sets of nodes that keep the same
 * set of particles (section 5), which Shape-Matching and RBF compute once.
 */
#ifndef MGMFilter_h
#define MGMFilter_h

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace mgm
{
enum class FilterMode
{
  Count,        ///< the Count best (Count = 1: the nearest, "one particle per vertex")
  Interval,     ///< the weights within [Low, High] (relative: weight - best weight)
  AtLeast,      ///< the interval's particles, completed with the next best up to Count
  NonPlanar,    ///< the 4 best that are not coplanar at rest (SOFA's barycentric mapping)
  InsideVolume, ///< the particles inside the volumes around the node (Müller et al. 2005)
};

struct FilterInput
{
  const std::int64_t* FloodIds = nullptr; ///< FloodWidth particle indices per node, -1 padded
  const double* FloodWeights = nullptr;   ///< aligned with FloodIds
  std::size_t NumberOfNodes = 0;
  int FloodWidth = 0;
  const double* Coefficients = nullptr; ///< per particle index, > 0; null: all 1
  std::size_t NumberOfParticles = 0;
};

struct FilterParameters
{
  FilterMode Mode = FilterMode::Count;
  int Count = 1;
  double Low = 0.0;
  double High = std::numeric_limits<double>::infinity();
  bool Relative = true;                  ///< Interval/AtLeast: bounds on weight - best weight
  const double* RestParticles = nullptr; ///< NonPlanar: xyz at rest per particle index
  const std::int64_t* AllowedOffsets = nullptr; ///< InsideVolume: per node, the allowed
  const std::int64_t* Allowed = nullptr;        ///< particle indices (ascending), compressed rows
};

/// Components per node of the selection's output: Count, 4 (NonPlanar) or FloodWidth.
int FilterWidth(const FilterInput& input, const FilterParameters& parameters);

/**
 * Keep, for each node, the particles the rule selects among its candidates, ascending by
 * scaled weight (ties: lower particle index), -1 padded to FilterWidth. Throws
 * mgm::Error on Count < 1, a coefficient <= 0 or not finite, Low > High, or a rule's
 * missing input.
 */
void Select(const FilterInput& input,
  const FilterParameters& parameters,
  std::int64_t* ids,
  double* weights);

/// How flat a triangle or tetrahedron of particles may be and still count as spanning:
/// twice its area over its longest edge squared, six times its volume over the longest
/// edge cubed (a regular tetrahedron: 0.87 and 0.71). Flatter ones would give
/// barycentric coordinates of the order of its inverse.
constexpr double NonPlanarTolerance = 1e-3;

/**
 * NonPlanar rule on one node: from `candidates` (particle indices, best first) pick the
 * first, then the next distinct point, then the next not collinear, then the next not
 * coplanar with the three (CGAL's exact predicates, and not flatter than
 * NonPlanarTolerance). Returns how many were picked (4 unless the candidates are
 * degenerate) into picked[0..3].
 */
int PickNonPlanar(const double* restParticles,
  const std::vector<std::int64_t>& candidates,
  std::int64_t picked[4]);

/// The particle set a node keeps: its `width` ids without the -1 padding, ascending.
void NodeParticleSet(const std::int64_t* ids,
  std::size_t node,
  int width,
  std::vector<std::int64_t>& set);

/**
 * Cluster id of each node: nodes whose kept particle sets are equal (as sets) share an id.
 * Ids number the distinct sets in ascending (lexicographic) order of their sorted
 * particle indices: deterministic, and independent of the nodes' order.
 * Returns the number of clusters.
 */
std::int64_t LabelClusters(const std::int64_t* ids,
  std::size_t numberOfNodes,
  int width,
  std::int64_t* clusters);
/**
 * For each of `numberOfNodes` nodes (xyz in `nodes`), the particle of least scaled distance
 * |x - p| c_p (`coefficients`, null: all 1; ties: the lower index) into `ids` and that
 * distance into `distances` (the filter's unreached nodes, NearestParticle). When every
 * coefficient is the same, a grid of the particles is searched ring by ring around each
 * node; else every particle is scanned. In parallel; the same for any number of threads.
 */
void NearestScaledParticles(const double* nodes,
  std::size_t numberOfNodes,
  const double* particles,
  std::size_t numberOfParticles,
  const double* coefficients,
  std::int64_t* ids,
  double* distances);
} // namespace mgm

#endif
