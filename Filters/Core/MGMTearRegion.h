// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMTearRegion.h
 * @brief A tear (paper 4.3) made on the part of the mesh it visits: the region cut out
 * in the mesh's own order, torn there, checked to have stayed inside, written back.
 *
 * A tear is local: it visits the influence areas of the particles involved, the points a
 * remap grows into, and the cells around them (MGMTear.h). Cut out with the mesh's order
 * kept (points and cells ascending by their index in the whole mesh), such a region tears
 * as the whole mesh does: every choice of the tear depends on the order of indices only.
 * The region's mesh marks its rim (points with cells outside) and the particles whose
 * areas it holds whole; a tear that looks at a rim point's cells or at an area not held
 * whole says so (TearingMesh::LeftRegion, MissingAreas), and is made again on a larger
 * region. That is what lets a mesh split over processes tear without gathering it whole:
 * each piece gives its part of the region (CutRegion), the parts are merged
 * (MergeRegionParts), and every process that holds a part tears the same region.
 *
 * @sa TearingMesh TearByRegions (MGMTearPieces.h)
 */
#ifndef MGMTearRegion_h
#define MGMTearRegion_h

#include "MGMTear.h"

#include <cstdint>
#include <vector>

namespace mgm
{
/// A part of a tearing mesh, every point and cell named by its index in the whole mesh:
/// what a tear reads and writes of them.
struct TearRegionPart
{
  int Width = 0;
  std::vector<std::int64_t> Points; ///< whole index of each point, ascending
  std::vector<double> Rest;         ///< xyz per point
  std::vector<std::int64_t> Ids;    ///< Width particle indices per point
  std::vector<double> Weights;      ///< Width per point
  std::vector<std::int64_t> SourcePoint, DataPoint;
  std::vector<char> Changed;
  std::vector<char> Rim; ///< the point has a live cell outside the region
  /// per point: the edge it was inserted on (whole indices), A = -1 for the others
  std::vector<TearingMesh::EdgePoint> Edges;
  std::vector<std::int64_t> Cells; ///< whole index of each cell, ascending
  VolumeCells Faces;               ///< their faces, points named by whole index
  std::vector<std::int64_t> SourceCell;
  std::vector<char> Alive;     ///< per cell (a torn region: the split cells are dead)
  std::vector<char> FaceCrack; ///< per face of Faces
  /// Optional: xyz per point where the points are now (a tear places its new points by them)
  std::vector<double> Positions;

  std::size_t NumberOfPoints() const { return this->Points.size(); }
  std::size_t NumberOfCells() const { return this->Cells.size(); }
};

/**
 * The region of a tear for `particles` (indices), on one mesh: the live cells around the
 * points of their areas and `rings` rings of cells around those (cells sharing a point),
 * ascending.
 */
std::vector<std::int64_t> RegionCells(const TearingMesh& mesh,
  const std::vector<std::int64_t>& particles,
  int rings);

/// The points of the areas of `particles`, each once, ascending.
std::vector<std::int64_t> AreaPoints(const TearingMesh& mesh,
  const std::vector<std::int64_t>& particles);

/**
 * One ring of a region's growth: the live cells around the points of `front` that are not
 * in yet (cellIn) join `cells`; their points not in yet (pointIn) are the next front.
 */
void GrowRegion(const TearingMesh& mesh,
  const std::vector<std::int64_t>& front,
  std::vector<char>& cellIn,
  std::vector<char>& pointIn,
  std::vector<std::int64_t>& cells,
  std::vector<std::int64_t>& next);

/// The particles with a point of `mesh` in a live cell (whole index through `wholePoint`,
/// empty: the same) that is not among `regionPoints` (ascending): their areas are not whole.
std::vector<std::int64_t> AreasNotIn(const TearingMesh& mesh,
  const std::vector<std::int64_t>& regionPoints,
  const std::vector<std::int64_t>& wholePoint = {});

/**
 * The part of `mesh` on its live cells `cells` (ascending) and their points. `wholePoint`
 * and `wholeCell` give the whole mesh's index of each of mesh's points and cells, ascending
 * with them (empty: mesh is the whole mesh). A point is on the rim when a live cell of
 * `mesh` not in `cells` holds it. A piece of a mesh split over processes gives, in
 * `regionPoints` (whole indices, ascending), the points of the whole region: those of them
 * that only its other cells hold are in its part too, on the rim, so that the merge of
 * the parts knows every rim point.
 */
TearRegionPart CutRegion(const TearingMesh& mesh,
  const std::vector<std::int64_t>& cells,
  const std::vector<std::int64_t>& wholePoint = {},
  const std::vector<std::int64_t>& wholeCell = {},
  const std::vector<std::int64_t>& regionPoints = {},
  const double* positions = nullptr);

/// The parts of one region (from the pieces of a mesh) as one: points and cells by their
/// whole index, each once; a point on the rim where any part says so. Throws mgm::Error
/// when a point that no cell of the parts holds is listed.
TearRegionPart MergeRegionParts(const std::vector<TearRegionPart>& parts);

/**
 * The region as a tearing mesh of its own, numbered in its order. `areaWhole` says for
 * each of the `numberOfParticles` particles whether the region holds every point of its
 * area; `wholePoints` is the whole index of the first point its tears add. Throws
 * mgm::Error on an inconsistent region.
 */
TearingMesh RegionMesh(const TearRegionPart& region,
  std::size_t numberOfParticles,
  std::vector<char> areaWhole,
  std::int64_t wholePoints);

/**
 * After tears of RegionMesh(region) (`torn`), the region as it is now: its points and
 * cells first, then the new ones, numbered after the whole mesh's `wholePoints` and
 * `wholeCells` in the order the tears made them (as the whole mesh numbers them).
 * `results` (the tears', in order) are renumbered into the whole mesh.
 */
TearRegionPart TornRegion(const TearRegionPart& region,
  const TearingMesh& torn,
  std::int64_t wholePoints,
  std::int64_t wholeCells,
  std::vector<TearResult>& results);

/// A piece of a mesh split over processes, in the whole mesh's numbering.
struct TearPieceNumbering
{
  std::vector<std::int64_t> WholePoint, WholeCell; ///< of each of the piece's points, cells
  std::int64_t WholePoints = 0, WholeCells = 0;    ///< the next new index of the whole mesh
  std::vector<std::int64_t> OwnSourceCells; ///< the piece's original cells (whole), ascending
  /// The piece's point of whole index v (-1: none), from WholePoint.
  std::int64_t LocalPoint(std::int64_t v) const;
  std::int64_t LocalCell(std::int64_t c) const;
  /// Make the lookups (after WholePoint or WholeCell changed other than by WriteRegion).
  void Index();
  /// The lookups: (whole, local) ascending, one per whole index (WriteRegion extends them).
  std::vector<std::pair<std::int64_t, std::int64_t>> PointIndex, CellIndex;
};

/**
 * Write a region torn into the piece it was cut from (`before`: the region cut, `after`:
 * TornRegion of it, `piece`: the piece's numbering; a whole mesh is a piece numbered as
 * itself). The piece keeps the region's cells it holds and the new cells of its original
 * cells, with their faces, cracks and the new points they use; its points take their
 * particles; the stars follow, and so does the numbering.
 */
void WriteRegion(TearingMesh& mesh,
  const TearRegionPart& before,
  const TearRegionPart& after,
  TearPieceNumbering& piece);

/// How a tear on regions went: the attempts, and the last region's size.
struct TearRegionStatistics
{
  int Attempts = 0;
  std::size_t Cells = 0, Points = 0;
  int Rings = 0; ///< of the last region
};

/**
 * After tears that left their region (`region`, the region's mesh, cut as `before`): the
 * particles and rings of the next region. A tear that read areas the region did not hold
 * whole gets them and those of every particle of the region's points (its neighbours);
 * else twice the rings. Throws mgm::Error when nothing would grow.
 */
void NextRegion(const TearingMesh& region,
  const TearRegionPart& before,
  std::vector<std::int64_t>& particles,
  int& rings);

/// The particles whose areas a tear between the groups reads first: the groups' and those
/// of the points of their areas, ascending.
std::vector<std::int64_t> TearParticles(const TearingMesh& mesh,
  const std::vector<std::int64_t>& groupI,
  const std::vector<std::int64_t>& groupJ);
} // namespace mgm

#endif
