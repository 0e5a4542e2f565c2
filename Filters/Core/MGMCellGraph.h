// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMCellGraph.h
 * @brief The topological graph of paper 4.1.1: nodes are cells of dimension i, arcs the
 * adjacencies through cells of dimension j != i.
 *
 * Nodes are the mesh vertices (i = 0) or its volumes (i = 3). Two vertices are adjacent
 * when they share an edge (j = 1, the classical graph of a mesh), a face (j = 2) or a
 * volume (j = 3); two volumes when they share a vertex (j = 0), an edge (j = 1) or a
 * face (j = 2). The mesh is given as volumes -> faces -> points, which describes every
 * volumetric cell type alike, polyhedra included (edges are the sides of the faces).
 */
#ifndef MGMCellGraph_h
#define MGMCellGraph_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mgm
{
/// Volumetric cells by their faces: cell c has faces CellFaceOffsets[c] .. [c+1]-1, face f
/// has the points FacePoints[FaceOffsets[f] .. FaceOffsets[f+1]-1], in order around it.
struct VolumeCells
{
  std::size_t NumberOfPoints = 0;
  std::vector<std::int64_t> CellFaceOffsets{ 0 };
  std::vector<std::int64_t> FaceOffsets{ 0 };
  std::vector<std::int64_t> FacePoints;

  std::size_t NumberOfCells() const { return CellFaceOffsets.size() - 1; }
  /// The distinct points of cell c, ascending.
  std::vector<std::int64_t> CellPoints(std::size_t c) const;
  /// The same into `ids` (its storage reused: no allocation in a loop over cells).
  void CellPoints(std::size_t c, std::vector<std::int64_t>& ids) const;
};

/// The four points of a cell given by four triangles (`q`: its 12 face point ids), in
/// the order they first appear, when the cell is a tetrahedron: four distinct points, all
/// named by its first two faces. False for a degenerate cell (then `points` is unspecified).
inline bool TetrahedronPoints(const std::int64_t* q, std::int64_t points[4])
{
  if (q[0] == q[1] || q[1] == q[2] || q[0] == q[2])
  {
    return false;
  }
  points[0] = q[0];
  points[1] = q[1];
  points[2] = q[2];
  points[3] = -1;
  for (int k = 3; k < 6 && points[3] < 0; ++k)
  {
    points[3] = q[k] != q[0] && q[k] != q[1] && q[k] != q[2] ? q[k] : -1;
  }
  for (int k = 3; k < 12 && points[3] >= 0; ++k)
  {
    if (q[k] != q[0] && q[k] != q[1] && q[k] != q[2] && q[k] != points[3])
    {
      return false;
    }
  }
  return points[3] >= 0;
}

/// An undirected graph in compressed rows: the neighbours of node n are
/// Targets[Offsets[n] .. Offsets[n+1]-1], ascending, without repetition or n itself.
struct Graph
{
  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Targets;

  std::size_t NumberOfNodes() const { return Offsets.size() - 1; }
  std::size_t NumberOfArcs() const { return Targets.size(); } ///< directed: twice the edges
};

/**
 * Build the graph whose nodes have dimension `nodeDimension` (0 or 3) and whose arcs go
 * through cells of dimension `arcDimension` (1-3 for vertices, 0-2 for volumes).
 * Throws mgm::Error for another pair.
 */
Graph BuildCellGraph(const VolumeCells& cells, int nodeDimension, int arcDimension);

/// Connected components of a graph: a label per node (numbered from 0 by lowest node).
std::vector<std::int64_t> ConnectedComponents(const Graph& graph, std::int64_t& numberOfComponents);

/// Union-find: the root of a's set (path halving).
inline std::int64_t FindRoot(std::vector<std::int64_t>& parent, std::int64_t a)
{
  while (parent[a] != a)
  {
    a = parent[a] = parent[parent[a]];
  }
  return a;
}

/// Call edge(a, b) for every side of every face of the cells with alive[c] != 0 (an edge
/// is met once per face around it).
template<typename Edge>
void ForEachFaceSide(const VolumeCells& cells, const std::vector<char>& alive, Edge edge)
{
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (!alive[c])
    {
      continue;
    }
    for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
    {
      const std::int64_t b = cells.FaceOffsets[f], n = cells.FaceOffsets[f + 1] - b;
      for (std::int64_t k = 0; k < n; ++k)
      {
        edge(cells.FacePoints[b + k], cells.FacePoints[b + (k + 1) % n]);
      }
    }
  }
}
} // namespace mgm

#endif
