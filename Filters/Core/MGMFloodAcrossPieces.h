// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMFloodAcrossPieces.h
 * @brief The topological flood (paper 4.1.1) of a mesh split into pieces, one per process:
 * the pieces' parts of the relaxation that makes it equal to the flood of the whole mesh.
 *
 * Every piece floods its own cells; a path that leaves a piece goes through a vertex that
 * the neighbouring piece shares (vertex nodes) or from a volume to one of the other piece
 * through a vertex, edge or face both touch (volume nodes: then a received list, plus
 * the arc's and the entered volume's weights, is a list of the local volume). So the pieces trade
 * the K-best lists of their shared vertices, and each one re-floods with what it received as extra
 * roots (a received (vertex, particle, weight) is a root of that particle at that weight), until no
 * list of a shared vertex improves anywhere. The lists only improve, so it ends; at the end each
 * piece's lists are the whole mesh's (a shortest path is cut, at the shared vertices it
 * crosses, into paths inside pieces). Ties keep the lower particle index, as in one piece.
 * The communication is the caller's; these functions are local and thread-free.
 */
#ifndef MGMFloodAcrossPieces_h
#define MGMFloodAcrossPieces_h

#include "MGMCellGraph.h"        // VolumeCells
#include "MGMTopologicalFlood.h" // FloodRoot

#include <cstdint>
#include <vector>

namespace mgm
{
/// A (vertex, particle, weight) of a shared vertex's K-best list, as the pieces trade it.
struct SharedEntry
{
  std::int64_t Vertex;   ///< global id when traded, then the receiving piece's node index
  std::int64_t Particle; ///< particle index (the same on every piece: all hold every particle)
  double Weight;
};

/**
 * Adds, for every received entry that would improve this piece's list of its vertex
 * (`ids` / `weights`, K per node, from the last flood), a root of that particle at that
 * vertex and weight (or lowers the weight of that root). Returns how many improved.
 */
std::size_t AddNeighbourRoots(const std::vector<SharedEntry>& received,
  const std::int64_t* ids,
  const double* weights,
  int K,
  std::vector<std::vector<FloodRoot>>& roots);

/// A candidate root of a particle: its distance, the node's position and global id.
struct RootCandidate
{
  double Distance;
  double Position[3];
  std::int64_t GlobalId;
};

/**
 * The k nearest nodes of the whole mesh from every piece's candidates (each piece its k
 * nearest of its own, padded with GlobalId -1): the k smallest by distance, then position
 * in x, y, z order (as one piece chooses among equally near nodes), each node once (a
 * shared vertex is every neighbouring piece's candidate).
 */
std::vector<RootCandidate> NearestOfAll(const std::vector<RootCandidate>& candidates, int k);
/// Where a volume may touch a volume of another piece: one of its sub-cells through which
/// volumes are adjacent (a vertex, an edge or a face: the graph's arc dimension).
struct VolumeContact
{
  std::int64_t Volume;
  std::vector<std::int64_t> Points; ///< the sub-cell's points, ascending
};

/**
 * For volume nodes: every volume's sub-cells of dimension `arcDimension` (0, 1 or 2) whose
 * points are all `shared` with other pieces (only those can be another piece's too), each
 * once per volume. Across pieces a path from volume to volume goes through one of them.
 */
std::vector<VolumeContact> BoundaryContacts(const VolumeCells& cells,
  int arcDimension,
  const std::vector<char>& shared);
} // namespace mgm

#endif
