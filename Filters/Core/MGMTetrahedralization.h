// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @file MGMTetrahedralization.h
 * @brief Surface triangles -> tetrahedra, through TetGen 1.5 (constrained Delaunay).
 *
 * The geometrical model of the paper (3.2) is a volumetric mesh; users often have only a
 * closed surface. TetGen fills it with tetrahedra whose boundary is that surface.
 */
#ifndef MGMTetrahedralization_h
#define MGMTetrahedralization_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mgm
{
struct TetrahedralizationParameters
{
  double RadiusEdgeRatio = 1.4; ///< TetGen's -q bound on circumradius / shortest edge; <= 0: no quality refinement
  double MaximumVolume = -1.0;  ///< TetGen's -a bound on each tetrahedron's volume; <= 0: none
};

struct TetrahedralMesh
{
  std::vector<double> Points;              ///< xyz interleaved
  std::vector<std::int64_t> Tetrahedra;    ///< 4 point ids per tetrahedron
};

/**
 * Tetrahedralize the closed surface given by `points` (xyz interleaved) and `triangles`
 * (3 ids each). Throws mgm::Error with TetGen's diagnosis when the surface cannot be
 * meshed (self-intersections, open boundary, degenerate input).
 */
TetrahedralMesh Tetrahedralize(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles, const TetrahedralizationParameters& parameters);

/**
 * Repair self-intersections of a triangle surface in place with CGAL
 * (autorefinement, then removal and hole filling where autorefinement cannot).
 * Returns the number of intersecting face pairs found before the repair (0: untouched).
 * Throws mgm::Error when intersections remain.
 */
std::size_t RepairSelfIntersections(std::vector<double>& points, std::vector<std::int64_t>& triangles);
} // namespace mgm

#endif
