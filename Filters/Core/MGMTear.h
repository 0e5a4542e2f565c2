// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMTear.h
 * @brief The topological mapping of paper 4.3: a volumetric mesh that tears along the
 * frontier between the influence areas of two particles.
 *
 * The influence area G_i of particle P_i is the set of points whose association (the
 * filtered geometrical mapping, 4.1.2) holds P_i. The frontier between G_i and G_j is
 * - well-defined, shared (Figure 4.1.a): G_i and G_j meet in a thin layer of points, each
 *   next to both exclusive parts; the cut follows those points;
 * - well-defined, touching (Figure 4.2.a): disjoint, but a mesh edge joins them; the cut
 *   runs between points: the edges from G_i to G_j get a new point (4.2.b), and every cell
 *   across is split in two (Figure 6, MGMCellSplit);
 * - ill-defined (Figure 5): overlapping, or disjoint and not touching. It is remapped
 *   locally with another parameter: the points of G_i u G_j go to the nearer of P_i, P_j
 *   at rest (the geometric flood with one particle kept, restricted to the two), which
 *   gives a touching frontier when the union is connected; areas still apart (other
 *   particles' points between, 5.2) grow by a local flood through the mesh edges, ring by
 *   ring, until they meet; when no path joins them within as many points as they hold,
 *   no tear.
 * Then the faces between the two sides are unsewn (MGMUnsew), and each side keeps only its
 * own particle: the points on P_i's side lose P_j and those on P_j's side lose P_i; new
 * points take the particles of the edge end on their side; and every particle of the
 * frontier keeps only the part of its area still connected to it (the local re-flood that
 * cannot cross the cut: a point cut off from all its particles takes a neighbour's).
 * Everything is local: the work visits the areas of the particles involved and their cells.
 */
#ifndef MGMTear_h
#define MGMTear_h

#include "MGMCellGraph.h"
#include "MGMUnsew.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace mgm
{
enum class Frontier
{
  NoCells = 0,    ///< one of the particles drives no point
  Shared = 1,     ///< well-defined, through shared points (Figure 4.1)
  Touching = 2,   ///< well-defined, between points (Figure 4.2)
  Remapped = 3,   ///< ill-defined (Figure 5), made well-defined by the local remap
  IllDefined = 4, ///< ill-defined even after the remap: not torn
};
const char* FrontierName(Frontier frontier);

struct TearResult
{
  Frontier Type = Frontier::NoCells;
  std::vector<std::int64_t> SourceCells;   ///< original cells split or unsewn, ascending
  std::size_t SplitCells = 0;              ///< cells cut in two
  std::size_t Inserted = 0;                ///< points inserted on edges
  std::size_t FrontierPoints = 0;          ///< points of the unsewn faces
  std::size_t Duplicated = 0;              ///< copies made by the unsewing
  std::vector<std::int64_t> ChangedPoints; ///< points whose particles changed (new included)
  std::vector<std::pair<std::int64_t, std::int64_t>> Copies; ///< (copy, point) of the unsewing
};

/// Signed volume of cell c at `points` (faces fanned from one point): positive when the
/// faces turn outwards (counterclockwise seen from outside).
double CellVolume(const VolumeCells& cells, std::size_t c, const double* points);

/// A mesh of volumes with, for every point, its rest position and its particles.
class TearingMesh
{
public:
  /// `ids` / `weights` (may be null): `width` particle indices (and weights) per point,
  /// -1 padded. `numberOfParticles` bounds the indices.
  TearingMesh(const VolumeCells& cells,
    const double* restPoints,
    const std::int64_t* ids,
    const double* weights,
    int width,
    std::size_t numberOfParticles);

  /// Tear along the frontier between particles pi and pj (indices), at rest positions
  /// `restParticles` (xyz per particle).
  TearResult Tear(std::int64_t pi, std::int64_t pj, const double* restParticles);
  /// The same between two groups of particles (disjoint): G_i is the union of the areas
  /// of the first group, G_j of the second (several events that separate two pieces).
  TearResult Tear(const std::vector<std::int64_t>& groupI,
    const std::vector<std::int64_t>& groupJ,
    const double* restParticles);

  std::size_t NumberOfPoints() const { return this->Cells.NumberOfPoints; }
  std::size_t NumberOfParticles() const { return this->Areas.size(); }
  /// Every cell ever made; the live ones have Alive[c] != 0 (a split cell dies).
  VolumeCells Cells;
  std::vector<char> Alive;
  std::vector<std::int64_t> SourceCell;  ///< the original cell each cell comes from
  std::vector<std::int64_t> SourcePoint; ///< the original point, -1 for inserted points
  /// The original point whose data a point carries: its source point, or for a point
  /// inserted on an edge (and its copies) the first end's.
  std::vector<std::int64_t> DataPoint;
  std::vector<double> Rest;      ///< xyz at rest per point
  std::vector<std::int64_t> Ids; ///< Width per point
  std::vector<double> Weights;   ///< Width per point
  int Width = 0;
  std::vector<char> Changed;   ///< the point's particles are not its source point's
  std::vector<char> FaceCrack; ///< per face of Cells: a face of a tear
  /// Points inserted on edges (and their copies): x = (1 - T) x_A + T x_B at rest.
  struct EdgePoint
  {
    std::int64_t A, B;
    double T;
  };
  std::map<std::int64_t, EdgePoint> Inserted;

  /// Points sharing an edge with v (sides of the faces around it), ascending.
  std::vector<std::int64_t> EdgeNeighbours(std::int64_t v) const;
  /// The same into `result` (its storage reused).
  void EdgeNeighbours(std::int64_t v, std::vector<std::int64_t>& result) const;

  /// A region of a larger mesh (MGMTearRegion.h), numbered in the larger mesh's order:
  /// per point, its star reaches outside the region (empty: the whole mesh); per
  /// particle, its whole area is here (empty: all are).
  std::vector<char> Rim, AreaWhole;
  /// The larger mesh's index of each point (empty: the same), and of the first point the
  /// region's tears add (the next ones follow): inserted points name their edge's ends by it.
  std::vector<std::int64_t> WholePoint;
  std::int64_t WholeNewPoint = 0;
  std::int64_t WholeIndex(std::int64_t v) const
  {
    const auto n = static_cast<std::int64_t>(this->WholePoint.size());
    return this->WholePoint.empty() ? v : v < n ? this->WholePoint[v] : this->WholeNewPoint + v - n;
  }
  /// Set by a tear that looked at the cells of a rim point (LeftRegion), or at the area
  /// of a particle not whole here (MissingAreas): its result may not be the larger mesh's.
  mutable bool LeftRegion = false;
  mutable std::vector<std::int64_t> MissingAreas;

private:
  friend struct TearSession;      // the steps of one tear (MGMTearSession.h)
  friend struct TearRegionAccess; // a region cut out and written back (MGMTearRegion.cxx)
  /// The cells around v (ascending), and the points of particle p: what a tear reads
  /// through these, a region checks it holds.
  const std::vector<std::int64_t>& StarOf(std::int64_t v) const
  {
    if (static_cast<std::size_t>(v) < this->Rim.size() && this->Rim[v]) // (new points: inside)
    {
      this->LeftRegion = true;
    }
    return this->Stars[v];
  }
  const std::vector<std::int64_t>& AreaOf(std::int64_t p) const
  {
    if (!this->AreaWhole.empty() && !this->AreaWhole[p])
    {
      this->MissingAreas.push_back(p);
    }
    return this->Areas[p];
  }
  /// CellsWithAll (MGMTearSession.h) of the stars of [first, last).
  void CellsWithAll(const std::int64_t* first,
    const std::int64_t* last,
    std::vector<std::int64_t>& common) const;
  PointStars Stars;
  std::vector<std::vector<std::int64_t>> Areas; ///< points of each particle
  /// EdgeNeighbours of the points asked so far, forgotten where the cells change.
  std::vector<std::vector<std::int64_t>> KnownNeighbours;
  std::vector<char> NeighboursKnown;
  /// The dense tables of a tear's maps (MGMIndexMap.h) and of the re-flood's marks: kept
  /// between tears, so that a tear costs its region, not the mesh.
  std::vector<int> MemberTable, SideTable, CellSideTable, PieceTable;
  std::vector<char> Marks, CellMarks;
  /// EdgeNeighbours' stamps: the call that last listed each point (not thread-safe)
  mutable std::vector<std::uint64_t> NeighbourStamp;
  mutable std::uint64_t NeighbourCalls = 0;
  /// A view of points (valid until the next change of the cells).
  struct PointList
  {
    const std::int64_t *First, *Last;
    const std::int64_t* begin() const { return First; }
    const std::int64_t* end() const { return Last; }
  };
  PointList Neighbours(std::int64_t v);
  void ForgetNeighbours(std::int64_t cell);
  void SetParticles(std::int64_t point, const std::int64_t* ids, const double* weights);
  /// The data of a new point (its id is the next one): its rest position, the original
  /// point it comes from (-1: inserted on an edge), the particles of point `from`; it
  /// counts as changed.
  void AppendPoint(const std::array<double, 3>& rest, std::int64_t source, std::int64_t from);
  /// Keep particle p only on the part of its area connected to it; list changed points.
  void Reflood(std::int64_t p, const double* restParticles, std::vector<std::int64_t>& changed);
};

/// The pieces of the live cells through shared faces (a label per cell, -1 for dead
/// ones), and the faces of live cells that no other live cell shares (cell-face indices
/// into Cells), in one pass.
void FaceConnectivity(const TearingMesh& mesh,
  std::vector<std::int64_t>& fragments,
  std::int64_t& numberOfFragments,
  std::vector<std::int64_t>& boundaryFaces);

enum class EventKind
{
  ParticleElongation = 0,
  ParticleCompression = 1,
  EdgeElongation = 2,
  EdgeCompression = 3,
  BrokenLink = 4,
};

/// An event of 4.3: a measure past a threshold, or a link the motion model broke.
struct TearEvent
{
  EventKind Kind = EventKind::ParticleElongation;
  std::int64_t A = -1, B = -1;   ///< particles (indices), or the edge's points
  std::int64_t Pi = -1, Pj = -1; ///< the particles whose frontier tears
  double Ratio = 1.0;            ///< length / rest length (broken links: 0)
  double Severity = 0.0;         ///< how far past its threshold; the order of handling
};

/// Pairs of particles whose influence areas meet or touch: the best particles of the two
/// ends of each mesh edge, and the first two particles of each point. With rest lengths.
struct ParticlePair
{
  std::int64_t A, B;
  double RestLength;
};
std::vector<ParticlePair> NeighbourPairs(const TearingMesh& mesh, const double* restParticles);

/// How near the thresholds a step's ratios came: the largest ratio at or below the
/// elongation threshold and the smallest above it, the largest below the compression
/// threshold and the smallest at or above it. Another threshold gives the same events at
/// that step when no ratio lies between the two.
struct EventMargins
{
  double ElongationBelow = -std::numeric_limits<double>::infinity();
  double ElongationAbove = std::numeric_limits<double>::infinity();
  double CompressionBelow = -std::numeric_limits<double>::infinity();
  double CompressionAbove = std::numeric_limits<double>::infinity();
  void Add(double ratio, double elongation, double compression)
  {
    if (elongation > 0.0)
    {
      (ratio > elongation ? this->ElongationAbove : this->ElongationBelow) =
        ratio > elongation ? std::min(this->ElongationAbove, ratio)
                           : std::max(this->ElongationBelow, ratio);
    }
    if (compression > 0.0)
    {
      (ratio < compression ? this->CompressionBelow : this->CompressionAbove) =
        ratio < compression ? std::max(this->CompressionBelow, ratio)
                            : std::min(this->CompressionAbove, ratio);
    }
  }
};

/**
 * Elongation (length / rest length > elongation) and compression (< compression) of the
 * pairs for the particles at `current`; thresholds <= 0 are off. Pairs of zero rest
 * length are skipped (counted in `skipped`). Every ratio goes into `margins` (optional).
 */
void ParticleEvents(const std::vector<ParticlePair>& pairs,
  const double* current,
  double elongation,
  double compression,
  std::vector<TearEvent>& events,
  std::size_t& skipped,
  EventMargins* margins = nullptr);

/// The same on the edges of the live cells, for the points at `current`; the event's
/// particles are the first of each end that the other end lacks (none: not listed).
void EdgeEvents(const TearingMesh& mesh,
  const double* current,
  double elongation,
  double compression,
  std::vector<TearEvent>& events,
  EventMargins* margins = nullptr);

/// Most severe first; ties by kind, then A, then B (deterministic).
void SortEvents(std::vector<TearEvent>& events);

/// One tear to make: between two groups of particles, for some of the events.
struct TearPlan
{
  std::vector<std::int64_t> GroupI, GroupJ;
  std::vector<std::size_t> Events; ///< indices into the events given, ascending
};

/// The connected pieces of n particles joined by `pairs`: a label per particle (the
/// smallest particle of its piece).
std::vector<std::int64_t> PiecesOf(const std::vector<ParticlePair>& pairs, std::size_t n);

/**
 * The tears for `events` (already chosen, in order), the pairs in `torn` being torn
 * (these events' included). Where the torn pairs leave the particles in pieces that no
 * untorn neighbour pair joins, the events between two pieces tear once, between the
 * pieces' areas (a cut across the whole frontier, not one crack per pair); the others tear
 * between their two particles (a crack that ends inside the volume).
 */
std::vector<TearPlan> PlanTears(const std::vector<ParticlePair>& pairs,
  const std::set<std::pair<std::int64_t, std::int64_t>>& torn,
  const std::vector<TearEvent>& events,
  std::size_t numberOfParticles);
} // namespace mgm

#endif
