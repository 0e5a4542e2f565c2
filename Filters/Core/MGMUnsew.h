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
#include <vector>

namespace mgm
{
struct UnsewResult
{
  VolumeCells Cells;                     ///< the same cells and faces, with the new point ids
  std::vector<std::int64_t> SourcePoint; ///< for every point of the result, the point it copies
  std::size_t Duplicated = 0;            ///< points added
};

/// A face's key: its three smallest point ids (faces of a conforming mesh differ in them).
std::array<std::int64_t, 3> FaceKey(const VolumeCells& cells, std::int64_t face);

/// Unsew the faces whose keys are in `cutFaces` (sorted or not).
UnsewResult UnsewFaces(const VolumeCells& cells,
  const std::vector<std::array<std::int64_t, 3>>& cutFaces);

/// Connected pieces of the cells through shared faces: a label per cell, from 0.
std::vector<std::int64_t> CellFragments(const VolumeCells& cells, std::int64_t& numberOfFragments);
} // namespace mgm

#endif
