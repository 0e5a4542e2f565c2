// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMSkinState.h
 * @brief What vtkMGMSkin keeps between frames, and the helpers its files share (the
 * binding in vtkMGMSkin.cxx, the cut in vtkMGMSkinCut.cxx, these in vtkMGMSkinHelpers.cxx).
 */
#ifndef vtkMGMSkinState_h
#define vtkMGMSkinState_h

#include "MGMSkin.h"
#include "vtkMGMSkin.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

class vtkCellArray;
class vtkGenericCell;

/// What the skin keeps between frames: the binding at rest, and its resolution against
/// the mesh's current cells (found again only when tears change them).
struct vtkMGMSkin::State
{
  // the binding at rest, per skin vertex
  vtkPolyData* Surface = nullptr;
  vtkMTimeType SurfaceTime = 0;
  std::array<double, 6> RestBounds{};
  std::vector<double> RestSkin, RestNormals;
  std::vector<mgm::SkinKind> Kind;
  std::vector<std::int64_t> Source; ///< the source cell bound to (-1: static)
  vtkSmartPointer<vtkUnsignedCharArray> KindArray;
  vtkSmartPointer<vtkIdTypeArray> PointIds;       ///< MGM_SkinPointId of the skin as it is cut
  vtkSmartPointer<vtkUnsignedCharArray> Material; ///< MGM_SkinMaterial of the uncut skin: 0
  // the mesh's cells when the binding was last resolved
  std::array<long long, 3> Topology{ -1, -1, -1 };
  std::vector<double> RestPoints;
  std::vector<std::int64_t> CellOffsets, CellPoints;
  mgm::SkinBinding Resolved;
  std::vector<std::int64_t> Cells, GradientOfVertex;
  std::vector<double> Gradients, Moved;
  std::vector<double> RestFrames;         ///< mgm::CellRestFrames of Cells (empty: to compute)
  std::vector<double> PreviousRestPoints; ///< the rest points of the cells Resolved names
  // the skin after the cuts (null while nothing is cut): its polygons, point and cell data
  vtkSmartPointer<vtkPolyData> CutSurface;
  std::vector<double> SkinRest, SkinNormals; ///< RestSkin, RestNormals and the cut's points
  std::size_t Spanning = 0;
  // the last frame's points and normals, written again in place while nothing else holds
  // them (a new frame then allocates nothing)
  vtkSmartPointer<vtkPoints> FramePoints;
  vtkSmartPointer<vtkDoubleArray> FrameNormals;
};

namespace mgm
{
namespace vtk
{
namespace skin
{
/// A binding in the making: per vertex its cell (-1: none yet), its weights (Width per
/// vertex, in the order of the cell's points) and its offset.
struct Search
{
  std::vector<std::int64_t> Chosen;
  std::vector<double> Weights, Offsets;
  int Width = 1;
};

/// The cells' points as CSR (64 bits).
void CellsOf(vtkUnstructuredGrid* mesh,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& points);

/// The cell each cell of `mesh` comes from (MGM_SourceCellId after a tear; else itself).
std::vector<std::int64_t> SourceCells(vtkUnstructuredGrid* mesh);

/// The weights, in the order of `cell`'s points, of `x` in the tetrahedron of the cell's
/// triangulation that holds it best (a tetrahedron's own barycentric coordinates): exact
/// for an affine motion; `rest` holds the mesh's points at rest.
void PolyhedronWeights(vtkGenericCell* cell,
  const double x[3],
  const std::vector<double>& rest,
  double* weights);

/// MGM_SkinBinding: the first `n` kinds of `kind`, a byte per skin point.
vtkSmartPointer<vtkUnsignedCharArray> KindArray(const std::vector<mgm::SkinKind>& kind,
  vtkIdType n);
/// Cells (polygons) from CSR offsets and points, the 64-bit ids handed over as they are.
vtkSmartPointer<vtkCellArray> CellArrayOf(const std::vector<std::int64_t>& offsets,
  const std::vector<std::int64_t>& points);
/// MGM_SkinPointId: for each skin point the point it stands for (`of`, n of them).
vtkSmartPointer<vtkIdTypeArray> PointIdArray(const std::vector<std::int64_t>& of);
/// The identity: points 0 to n - 1, each standing for itself.
inline std::vector<std::int64_t> Identity(std::size_t n)
{
  std::vector<std::int64_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::int64_t(0));
  return ids;
}
/// True when every cell of `mesh` is a tetrahedron.
bool TetrahedraOnly(vtkUnstructuredGrid* mesh);

/// A copy of `mesh` whose points are at rest (its points less MGM_Displacement), and those
/// points into `rest`.
vtkSmartPointer<vtkUnstructuredGrid> RestMesh(vtkUnstructuredGrid* mesh, std::vector<double>& rest);
} // namespace skin
} // namespace vtk
} // namespace mgm

#endif
