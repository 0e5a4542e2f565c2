// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMUnsew.h
 * @brief Unsewing faces between volumes: the topological operation of paper 4.3 (Figure
 * 4.1) when the frontier follows vertices.
 *
 * Given faces to cut, every vertex of a cut face gets one copy per group of the cells
 * around it that stay connected through faces not cut: a vertex on a cut that crosses the
 * mesh is duplicated, a vertex at the tip of an inner crack (where the cells still go round
 * the crack) is not. Cells keep their points otherwise; points keep their positions, so
 * volumes are unchanged. The building block of vtkMGMTear.
 */
#ifndef MGMUnsew_h
#define MGMUnsew_h

#include "MGMCellGraph.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace mgm
{
/// For every point, the cells that use it (ascending); cells with alive[c] == 0 are left
/// out (an empty `alive`: every cell).
using PointStars = std::vector<std::vector<std::int64_t>>;
PointStars BuildPointStars(const VolumeCells& cells, const std::vector<char>& alive = {});

/// A face's key: its three smallest point ids (faces of a conforming mesh differ in them).
std::array<std::int64_t, 3> FaceKey(const VolumeCells& cells, std::int64_t face);

/**
 * Unsew, around each of `points`, the faces flagged in `faceCut` (a flag per face of
 * `cells`; a face shared by two cells is cut when either side is flagged). Copies are
 * appended after the last point; `cells` and `stars` are updated in place, and the work
 * is local: it visits only the cells around `points`. Returns (copy, original) pairs.
 */
std::vector<std::pair<std::int64_t, std::int64_t>> UnsewAround(VolumeCells& cells,
  PointStars& stars,
  const std::vector<char>& faceCut,
  const std::vector<std::int64_t>& points);

struct UnsewResult
{
  VolumeCells Cells;                     ///< the same cells and faces, with the new point ids
  std::vector<std::int64_t> SourcePoint; ///< for every point of the result, the point it copies
  std::size_t Duplicated = 0;            ///< points added
};

/// Unsew the faces whose keys are in `cutFaces` (sorted or not), in the whole mesh.
UnsewResult UnsewFaces(const VolumeCells& cells,
  const std::vector<std::array<std::int64_t, 3>>& cutFaces);

/// Connected pieces of the cells through shared faces: a label per cell, from 0.
std::vector<std::int64_t> CellFragments(const VolumeCells& cells, std::int64_t& numberOfFragments);
} // namespace mgm

#endif
