// SPDX-License-Identifier: GPL-3.0-or-later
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
#include <string>
#include <vector>

namespace mgm
{
struct TetrahedralizationParameters
{
  double RadiusEdgeRatio =
    1.4; ///< TetGen's -q bound on circumradius / shortest edge; <= 0: no quality refinement
  double MaximumVolume = -1.0; ///< TetGen's -a bound on each tetrahedron's volume; <= 0: none
  bool PreserveSurface = true; ///< TetGen's -Y: the boundary is exactly the input triangles
};

struct TetrahedralMesh
{
  std::vector<double> Points;           ///< xyz interleaved
  std::vector<std::int64_t> Tetrahedra; ///< 4 point ids per tetrahedron
};

/**
 * Tetrahedralize the closed surface given by `points` (xyz interleaved) and `triangles`
 * (3 ids each). The surface is inspected first (InspectSurface): TetGen 1.5 may crash on
 * the error path of a self-intersecting or open surface, so such input never reaches it.
 * Throws mgm::Error naming the defect (CheckSurface, CheckTetrahedralizationParameters),
 * or with TetGen's diagnosis.
 */
TetrahedralMesh Tetrahedralize(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles,
  const TetrahedralizationParameters& parameters);

/// Coordinates beyond this magnitude are refused: TetGen 1.5's point sort does not end
/// on them.
constexpr double TetGenCoordinateLimit = 1e15;

/// Radius-edge ratio bounds below this are refused: TetGen's refinement does not end.
constexpr double SmallestRadiusEdgeRatio = 1.1;

/// Empty, or the first point (used or not) that is not finite or beyond
/// TetGenCoordinateLimit.
std::string CheckSurfacePoints(const std::vector<double>& points);

/**
 * Empty, or what makes the surface unfit for CGAL and TetGen: too few points or
 * triangles, a triangle naming a point that does not exist, a point (used or not) that
 * is not finite or beyond TetGenCoordinateLimit.
 */
std::string CheckSurface(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles);

/**
 * Empty, or why TetGen would not terminate or would not fit in memory with these
 * parameters on this surface: a radius-edge ratio in (0, SmallestRadiusEdgeRatio), a
 * MaximumVolume that asks for more tetrahedra than MemoryLimitBytes() holds (estimated
 * from the enclosed volume).
 */
std::string CheckTetrahedralizationParameters(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles,
  const TetrahedralizationParameters& parameters);

/// What keeps a triangle surface from bounding a volume.
struct SurfaceDefects
{
  std::size_t IntersectingPairs = 0; ///< pairs of triangles that intersect
  std::size_t Holes = 0;             ///< boundary cycles (0 for a closed surface)
};

/// Inspect a triangle surface with CGAL (robust predicates).
SurfaceDefects InspectSurface(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles);

/**
 * Merge the points of a triangle surface that lie at exactly the same place (a triangle
 * soup, as STL files and unmerged exports give), in place: each kept once, the triangles
 * renumbered, those left with two equal corners dropped. Returns the points merged away.
 */
std::size_t MergeCoincidentPoints(std::vector<double>& points,
  std::vector<std::int64_t>& triangles);

/**
 * Repair self-intersections of a triangle surface in place with CGAL
 * (holes closed, then intersecting triangles removed and their holes re-filled).
 * Returns the number of intersecting face pairs found before the repair (0: untouched).
 * Throws mgm::Error when the surface fails CheckSurface or intersections remain.
 */
std::size_t RepairSelfIntersections(std::vector<double>& points,
  std::vector<std::int64_t>& triangles);
} // namespace mgm

#endif
