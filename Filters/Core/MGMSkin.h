// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMSkin.h
 * @brief A render surface (the skin) carried by the mapped volumetric mesh: each skin
 * vertex is bound at rest to a cell of the mesh, and each frame it goes where that cell's
 * points take it.
 *
 * The binding of a vertex inside a cell is the cell's interpolation weights at the
 * vertex's rest position (barycentric coordinates for a tetrahedron): the vertex is the
 * weighted sum of the cell's moved points, exact under any affine motion of the cell. A
 * vertex a little outside the mesh is bound to its nearest cell: the weights of the
 * cell's point nearest to it, plus its rest offset from that point, carried by the cell's
 * deformation gradient F (the least-squares affine fit of the cell's points' motion,
 * exact for an affine motion). Normals follow the deformation as the cofactor F^-T n does.
 * After a tear, a vertex follows the piece of its cell that holds its rest position: the
 * binding names the cell's points, which are the piece's.
 *
 * Everything here works on raw arrays (xyz interleaved), in parallel, without VTK.
 */
#ifndef MGMSkin_h
#define MGMSkin_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace mgm
{
/// How a skin vertex is carried (the MGM_SkinBinding values).
enum class SkinKind : std::uint8_t
{
  Inside = 0,    ///< inside a cell at rest: the cell's weights
  Projected = 1, ///< outside, within the search radius: nearest cell, weights + offset
  Orphan = 2,    ///< beyond the radius: nearest cell as Projected, or static (Points empty)
};

/**
 * Per skin vertex v: its cell's points `Points[Offsets[v] .. Offsets[v + 1])` (mesh point
 * indices, none for a static vertex) with their `Weights`, its rest offset `Offset[3 v]`
 * (zero inside), and its kind. `Cell[v]` is the mesh cell it is bound to (-1: static).
 */
struct SkinBinding
{
  std::vector<std::int64_t> Cell;
  std::vector<SkinKind> Kind;
  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Points;
  std::vector<double> Weights;
  std::vector<double> Offset;

  std::size_t Size() const { return this->Kind.size(); }
  /// Append a vertex that moves as the mean of `vertices` (bound already): their points
  /// and weights over their number, their mean offset; in the cell of the first.
  void AddMean(const std::vector<std::int64_t>& vertices);
  /// Append a vertex bound to `cell` (-1: static) with `n` points and weights.
  void Add(SkinKind kind,
    std::int64_t cell,
    const std::int64_t* points,
    const double* weights,
    std::size_t n,
    const double offset[3]);
};

/// The barycentric coordinates `w` of `x` in the tetrahedron (a, b, c, d), extrapolated
/// outside it; false for a flat tetrahedron.
bool BarycentricWeights(const double* a,
  const double* b,
  const double* c,
  const double* d,
  const double* x,
  double w[4]);

/**
 * Point location in a mesh of tetrahedra (`cellOffsets` / `cellPoints`, 4 points per cell;
 * `points` xyz): for each query x (xyz in `queries`), with `near[q]` its nearest mesh point,
 * the tetrahedron that holds x among those of that point, else of the points of those
 * (two rings of its star), and x's barycentric weights in it (4 per query, in the cell's
 * point order). `cells[q]` = -1 where none holds it (the caller searches the whole mesh).
 * In parallel; the result does not depend on the threads. `progress` (optional) is called
 * with the share of queries done, 10 times, outside the parallel loops.
 */
void LocateInTetrahedra(const std::int64_t* cellOffsets,
  const std::int64_t* cellPoints,
  std::size_t numberOfCells,
  const double* points,
  std::size_t numberOfPoints,
  const double* queries,
  const std::int64_t* near,
  std::size_t numberOfQueries,
  std::int64_t* cells,
  double* weights,
  const std::function<void(double)>& progress = nullptr);

/// For each vertex from `first` on, the index in `cells` of its cell `cellOfVertex[v]`
/// (-1 for a static vertex, cell -1) into `indexOfVertex` (resized to the vertices), the
/// cells `cells` does not hold yet appended to it in the order the vertices meet them.
void IndexCellsOfVertices(const std::vector<std::int64_t>& cellOfVertex,
  std::size_t first,
  std::vector<std::int64_t>& cells,
  std::vector<std::int64_t>& indexOfVertex);

/// Numbers per cell in `CellRestFrames`: the rest points' mean (3), the inverse of their
/// scatter sum (X_i - X)(X_i - X)^T (9, row-major), 1 where it is invertible (else 0).
constexpr std::size_t RestFrameSize = 13;

/// What `CellDeformations` needs of each cell of `cells` at rest, computed once per binding.
std::vector<double> CellRestFrames(const std::int64_t* cellOffsets,
  const std::int64_t* cellPoints,
  const std::vector<std::int64_t>& cells,
  const double* restPoints);

/**
 * The deformation gradient of each cell of `cells` (CSR: `cellOffsets`, `cellPoints`):
 * F (3x3, row-major, 9 per cell) minimising sum_i |F (X_i - X) - (x_i - x)|^2 over its
 * points (X rest, x moved, X and x their means): exact for an affine motion; the identity
 * where the cell's points are degenerate (fewer than 4 not coplanar). After the 9 numbers
 * of every cell, their cofactors (the normals' map), 9 per cell: 18 per cell in all.
 * `restFrames` is `CellRestFrames` of the same cells.
 */
void CellDeformations(const std::int64_t* cellOffsets,
  const std::int64_t* cellPoints,
  const std::vector<std::int64_t>& cells,
  const double* restPoints,
  const std::vector<double>& restFrames,
  const double* movedPoints,
  std::vector<double>& gradients);

/**
 * Each frame: the skin's positions (`restSkin`: the static vertices' own) and, when
 * `restNormals` is given, its normals (unit, through each vertex's cell's F^-T).
 * `gradients` holds F for the cells in the order of `cellsOfGradient`, and
 * `gradientOfVertex[v]` names the one of vertex v (-1: none, static).
 */
void EvaluateSkin(const SkinBinding& binding,
  const double* movedPoints,
  const double* restSkin,
  const std::vector<double>& gradients,
  const std::vector<std::int64_t>& gradientOfVertex,
  double* skin,
  const double* restNormals,
  double* normals);
} // namespace mgm

#endif
