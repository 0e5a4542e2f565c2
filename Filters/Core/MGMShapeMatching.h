// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMShapeMatching.h
 * @brief Shape matching per cluster, paper 4.2.1 eq. 1 and Müller et al. 2005.
 *
 * For each cluster (nodes with the same particle set) the transformation that best maps
 * the particles' rest shape onto their current shape in the least-squares sense of eq. 1
 * moves its nodes: x^t = c^t + T (x^0 - c^0), with c the particles' centroids. Rigid: T
 * is the rotation R of the polar decomposition of A_pq = sum w (p - c^t) q^T (an SVD with
 * the reflection removed). Linear: T = beta A + (1 - beta) R, A = A_pq A_qq^-1 scaled to
 * unit determinant (volume kept). Quadratic: the same on the 9 quadratic terms of q.
 * Everything that depends on the rest shape only is computed once.
 */
#ifndef MGMShapeMatching_h
#define MGMShapeMatching_h

#include "MGMInterpolation.h" // Association

#include <memory>
#include <string>

namespace mgm
{
enum class ShapeMatchingMode
{
  Rigid,
  Linear,
  Quadratic,
};

class ShapeMatching
{
public:
  /// Precompute every cluster's rest shape. `weights` (per particle index, may be null)
  /// are eq. 1's omega; beta in [0, 1] blends the linear or quadratic fit with the rotation.
  ShapeMatching(const Association& association,
    const std::int64_t* clusters,
    const double* restNodes,
    const double* restParticles,
    std::size_t numberOfParticles,
    const double* weights,
    ShapeMatchingMode mode,
    double beta);
  ~ShapeMatching();

  /// Move every node (at `restNodes`, the positions given at construction) for the
  /// particles' current positions (OpenMP over clusters).
  void Apply(const double* restNodes,
    const double* currentParticles,
    double* movedNodes,
    double* displacements) const;

  /// Clusters whose particles cannot carry the chosen mode (collinear, coplanar, too few)
  /// and use a lower one (quadratic -> linear -> rigid -> translation); the first, said plainly.
  std::size_t Fallbacks() const;
  const std::string& FallbackReason() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Data;
};
} // namespace mgm

#endif
