// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMTearSession.h
 * @brief Private to the tear: the state that the steps of one tear (paper 4.3) share.
 *
 * TearingMesh::Tear runs the steps in order, each in the file of its figure:
 * - MGMTearFrontier.cxx: the two influence areas, the frontier's classification
 *   (Figure 4), the local remap and growth of an ill-defined frontier (Figure 5), the
 *   points the plane between the particles passes through;
 * - MGMTearCut.cxx: the cells across the frontier, split by the plane (Figure 6), and the
 *   points inserted on the cut edges (Figure 4.2.b);
 * - MGMTearSeparation.cxx: the faces between the two sides unsewn (Figure 4.1), each side
 *   keeping its own particles, and the local re-flood.
 */
#ifndef MGMTearSession_h
#define MGMTearSession_h

#include "MGMCellSplit.h"
#include "MGMGeometry.h"
#include "MGMIndexMap.h"
#include "MGMTear.h"

#include <array>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace mgm
{
/// Points of face f, in order.
inline std::vector<std::int64_t> FacePoints(const VolumeCells& cells, std::int64_t f)
{
  return { cells.FacePoints.begin() + cells.FaceOffsets[f],
    cells.FacePoints.begin() + cells.FaceOffsets[f + 1] };
}

/// Cells of `stars` holding every point of [first, last), ascending, into `common` (its
/// room kept between calls).
void CellsWithAll(const PointStars& stars,
  const std::int64_t* first,
  const std::int64_t* last,
  std::vector<std::int64_t>& common);

/// Six times the signed volume of a polyhedron (faces fanned to the first point of its
/// first face), from each point's position.
template<typename Position>
double PolyhedronDeterminant(const std::vector<std::vector<std::int64_t>>& faces, Position position)
{
  const double* apex = position(faces[0][0]);
  double total = 0.0;
  for (const auto& face : faces)
  {
    const double* p0 = position(face[0]);
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
    {
      total += TetrahedronDeterminant(apex, p0, position(face[i]), position(face[i + 1]));
    }
  }
  return total;
}

template<typename Position>
double PolyhedronVolume(const std::vector<std::vector<std::int64_t>>& faces, Position position)
{
  return PolyhedronDeterminant(faces, position) / 6.0;
}

/// One tear between the areas of two disjoint groups of particles.
struct TearSession
{
  TearSession(TearingMesh& mesh,
    const std::vector<std::int64_t>& groupI,
    const std::vector<std::int64_t>& groupJ,
    const double* restParticles);

  // MGMTearFrontier.cxx
  /// The areas G_i and G_j (Member); false when the groups are not valid or an area is empty.
  bool FindAreas(const std::vector<std::int64_t>& groupI, const std::vector<std::int64_t>& groupJ);
  /// Classify the frontier and give every point of the areas its side; false when it stays
  /// ill-defined (Result.Type says which).
  bool FindSides();
  /// Points that the plane between the particles passes (almost) through: on the frontier.
  void MovePointsOnThePlane();
  /// The cells around the points that have a side, ascending (found on the first call:
  /// call it between FindSides and SplitCellsAcross only).
  const std::vector<std::int64_t>& CellsAround();

  // MGMTearCut.cxx
  /// The cells across the frontier and their split; cells that cannot be split move the
  /// frontier onto the points once.
  void FindCellsAcross();
  void SideCellsAround();
  /// The cells across that cannot be split (indexAcross: their index in Across).
  std::vector<std::int64_t> SplitCandidates();
  /// Mark them and, through shared faces and edges, their neighbours across, not valid.
  void KeepWholeAround(std::vector<std::int64_t> invalid);
  /// The index of cell c in Across (ascending), or -1.
  std::int64_t IndexAcross(std::int64_t c) const;
  /// Insert the points of the cut edges and replace the split cells by their pieces.
  void SplitCellsAcross();

  // MGMTearSeparation.cxx
  /// Mark the faces between the two sides as cracks and unsew them; false when none.
  bool Unsew();
  /// The new cracks that would cut off a small piece (a sliver no particle holds) are not
  /// cut: the piece stays with the other side (Reattached: its points).
  void KeepSmallPiecesAttached();
  /// Each side keeps its own particles; the particles of the frontier are re-flooded.
  void SeparateParticles();
  /// The points of a piece kept attached take a neighbour's particles on their new side.
  void TakeNeighboursParticles();
  /// How many particles each point that a separation may change has now (before it).
  std::map<std::int64_t, int> CountParticles();
  /// The changed points that lost particles take their side's nearest ones again, from
  /// their neighbours, up to the count they had (`before`; new points: their
  /// neighbours' most).
  void RefillParticles(const std::map<std::int64_t, int>& before);

  // shared
  int MemberOf(std::int64_t v) const { return this->Member.Get(v); }
  int SideOf(std::int64_t v) const { return this->Side.Get(v); }
  /// The first particle of `group` in a point's list (else the group's first).
  std::int64_t FirstOf(std::int64_t v, const std::set<std::int64_t>& group) const;
  /// < 0 on P_i's side of the plane between particles i and j.
  double Bisector(const double* x, std::int64_t i, std::int64_t j) const;
  /// Where the plane between the ends' particles crosses edge a (-1) b (+1), off its ends.
  double CrossingParameter(std::int64_t a, std::int64_t b, bool clamp) const;
  std::array<double, 3> CrossingPoint(std::int64_t a, std::int64_t b) const;
  /// A point of P_i's side next to one of P_j's.
  bool Touching();

  TearingMesh& Mesh;
  const double* RestParticles;
  std::set<std::int64_t> InI, InJ;
  std::int64_t FirstNew;
  TearResult Result;
  IndexMap Member; ///< bit 1: in G_i, bit 2: in G_j
  IndexMap Side;   ///< -1: P_i's, +1: P_j's, 0: both (the frontier)
  // the cut
  IndexMap CellSide; ///< cells of the region and their side (0: across, or split)
  std::vector<std::int64_t> Across;
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> CrossingIndex;
  std::vector<CellPieces> Pieces;
  std::vector<std::int64_t> RegionCells; ///< CellsAround's
  std::vector<char> Valid;
  std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> Ends; ///< inserted: its edge
  // the separation
  struct NewCrack
  {
    std::int64_t F, G, C, D; ///< face F of cell C against face G of cell D, cut by this tear
  };
  std::vector<NewCrack> Cracks;
  std::vector<std::int64_t> FrontierPoints;
  std::vector<std::int64_t> Reattached;
};
} // namespace mgm

#endif
