// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMCellSplit.h
 * @brief Splitting one volume in two along the frontier between two particles (paper 4.3,
 * Figure 6), for any cell given by its faces (tetrahedra, hexahedra, wedges, polyhedra).
 *
 * Each point of the cell has a side: -1 (the first particle's), +1 (the second's) or 0
 * (on the frontier: shared by both particles, or driven by neither). An edge from -1 to +1
 * is cut at a new point (Figure 4.2.b), so the separation goes through edges only or also
 * through the 0 points (Figure 6.2). Every face is split along the chord between its two 0
 * points that separate its -1 and +1 runs; the pieces' open boundaries close on one cut
 * polygon, fanned into triangles from its smallest point id in both pieces (opposite
 * orientations), so that the two pieces' volumes add up to the cell's.
 */
#ifndef MGMCellSplit_h
#define MGMCellSplit_h

#include "MGMCellGraph.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace mgm
{
struct CellPieces
{
  /// Faces of each piece (points in order), the cut last (a fan of triangles).
  std::vector<std::vector<std::int64_t>> Negative, Positive;
  /// For every face of a piece: the cell's face it lies in (local index), -1 for the cut.
  std::vector<int> NegativeParent, PositiveParent;
};

/**
 * Split cell `c` of `cells`. `side(id)` gives a point's side, `crossing(a, b)` the point
 * that cuts the edge from a (-1) to b (+1). False, and no pieces, when the sides give no
 * single clear frontier in the cell (a face with more than two runs, two 0 points side
 * by side between runs, a face all 0, more than one cut polygon, or a cut polygon with more
 * than two points on one face): the paper's case
 * "all vertices associated with P_i and at least one with P_j" and its kin.
 */
bool SplitCell(const VolumeCells& cells,
  std::int64_t c,
  const std::function<int(std::int64_t)>& side,
  const std::function<std::int64_t(std::int64_t, std::int64_t)>& crossing,
  CellPieces& pieces);
} // namespace mgm

#endif
