// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMMotionMapping.h
 * @brief Displacement fields that move the mesh vertices, paper section 4.2.2.
 *
 * With the initial frame as reference, x^t = x^0 + D(x^0), where D interpolates the
 * displacements p_j^t - p_j^0 of the particles associated with the vertex.
 */
#ifndef MGMMotionMapping_h
#define MGMMotionMapping_h

#include <cstddef>
#include <cstdint>

namespace mgm
{
enum class MotionMethod
{
  Translation, ///< the first (best) associated particle only: a translating rigid block
  Mean,        ///< eq. 3: the mean displacement of the associated particles
};

/**
 * Move `numberOfNodes` nodes (xyz interleaved). `ids[node*width + k]` are particle indices
 * into `restParticles` and `currentParticles` (xyz interleaved, same order), -1 for none.
 * A node with no particle keeps its rest position. Writes `movedNodes` (may not alias
 * `restNodes`) and, when not null, the displacement of each node.
 */
void MapDisplacements(MotionMethod method,
  const double* restNodes,
  std::size_t numberOfNodes,
  const std::int64_t* ids,
  int width,
  const double* restParticles,
  const double* currentParticles,
  double* movedNodes,
  double* displacements);
} // namespace mgm

#endif
