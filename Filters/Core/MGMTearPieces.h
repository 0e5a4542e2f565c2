// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMTearPieces.h
 * @brief The tear (paper 4.3) of a mesh split over processes, each holding its piece.
 *
 * No process holds the whole mesh. A tear's region (MGMTearRegion.h) is found ring by
 * ring across the pieces, each piece gives its part of it, and every process tears the
 * merged region, the same steps everywhere (the tear is deterministic); each piece then
 * keeps its cells and the new cells of its original cells, with the new points they use,
 * numbered as the whole mesh numbers them. What the processes trade is the regions and the
 * points on their borders, not the mesh.
 *
 * The processes talk through a TearExchange: two all-gathers, which the VTK layer makes
 * from a vtkMultiProcessController (and a test from threads).
 */
#ifndef MGMTearPieces_h
#define MGMTearPieces_h

#include "MGMTearRegion.h"

#include <cstdint>
#include <vector>

namespace mgm
{
/// The collectives a piece's tear needs; every process calls them in the same order.
class TearExchange
{
public:
  virtual ~TearExchange() = default;
  /// Every process's `mine`, concatenated in process order.
  virtual std::vector<std::int64_t> AllGather(const std::vector<std::int64_t>& mine) = 0;
  virtual std::vector<double> AllGather(const std::vector<double>& mine) = 0;
};

/// Collective: the union of every process's `mine`, ascending.
std::vector<std::int64_t> UnionOverPieces(TearExchange& exchange, std::vector<std::int64_t> mine);

/// A piece of a mesh split over processes and how its tears reach the others.
struct TearPiece
{
  TearingMesh* Mesh = nullptr;
  TearPieceNumbering* Numbering = nullptr;
  TearExchange* Exchange = nullptr;
};

/**
 * Collective: TearByRegions on a piece, for the tears `plans` in order (a step's: one
 * region for them all). The region is found across the pieces and torn on every process;
 * the piece keeps its part. `positions` (xyz per point of the piece) places the new points
 * and the points whose particles changed on an edge, as the whole mesh's timeline places
 * them; it grows with the piece. The results are in the whole mesh's numbering, the same
 * on every process. The first region has `firstRings` rings around the areas (the rings
 * the last step's tears needed are a good start: fewer regions traded).
 */
std::vector<TearResult> TearPieceByRegions(const TearPiece& piece,
  const std::vector<TearPlan>& plans,
  const double* restParticles,
  std::vector<double>& positions,
  TearRegionStatistics* statistics = nullptr,
  int firstRings = 1);
/**
 * mesh.Tear(groupI, groupJ, restParticles) made on regions: the whole mesh as the one piece
 * of one process (TearPieceByRegions). The result and the mesh after it are those of
 * mesh.Tear; a way to see what a piece's tear does, on one process.
 */
TearResult TearByRegions(TearingMesh& mesh,
  const std::vector<std::int64_t>& groupI,
  const std::vector<std::int64_t>& groupJ,
  const double* restParticles,
  TearRegionStatistics* statistics = nullptr);

/**
 * Collective: FaceConnectivity of the whole mesh, for a piece: the fragment of each of its
 * live cells (-1 for dead ones) numbered as the whole mesh numbers them (in the order of
 * their first cells), joined across the pieces through their shared faces; the number of
 * fragments of the whole mesh; and the piece's faces that no other live cell of any piece
 * shares, or that are cracks.
 */
void PieceFaceConnectivity(const TearingMesh& mesh,
  const TearPieceNumbering& numbering,
  TearExchange& exchange,
  std::vector<std::int64_t>& fragments,
  std::int64_t& numberOfFragments,
  std::vector<std::int64_t>& boundaryFaces);
} // namespace mgm

#endif
