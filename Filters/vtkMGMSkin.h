// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMSkin
 * @brief   The user's render surface (the skin), carried by the mapped mesh and torn with it.
 *
 * Port 0 is the mapped mesh: the output of vtkMGMMotionMap, vtkMGMTear or vtkMGMMapping,
 * torn or not (its MGM_Displacement gives each point's rest position, its
 * MGM_SourceCellId the cell each piece comes from). Port 1 is the render surface at rest,
 * a vtkPolyData of triangles, quads or polygons with any arrays (texture coordinates,
 * normals, colours): SetSurfaceConnection. The output is the surface as the mesh moves
 * it, with every input array, its normals following the deformation, and the point array
 * MGM_SkinBinding (0 inside a cell, 1 projected onto the nearest cell, 2 orphan).
 *
 * Binding at rest, once while the surface and the rest mesh stay the same: a vertex inside
 * a cell takes its interpolation weights there (vtkStaticCellLocator, vtkCell weights;
 * every cell type MGM accepts); a vertex outside every cell but within SearchRadius binds
 * to its nearest cell and keeps its offset in that cell's frame; beyond the radius it is
 * an orphan, which Orphans decides: an error, the nearest cell whatever the distance, or
 * a static vertex. Each frame, a vertex is the weighted sum of its cell's moved points
 * (plus the offset through the cell's deformation): exact under an affine motion, and
 * nothing is searched again. After a tear (paper 4.3) a vertex follows the piece of its
 * cell that holds its rest position, found again only when the tears change the mesh.
 *
 * Breaking: a skin polygon whose corners end up in two fragments is cut along the crack
 * (in rest coordinates; the new points get every point array interpolated), and the rims
 * the cuts open are capped, each by a polygon of its rim's points triangulated
 * (CGAL's constrained Delaunay triangulation), with MGM_SkinMaterial = 1 (the skin's own
 * polygons 0) and texture coordinates of their own (the rim's plane): each fragment of a
 * closed asset is a closed surface. A cap's points copy its rim's (their own UVs and
 * normal); the point array MGM_SkinPointId names the point each stands for (itself, or
 * the rim point copied), so that a writer (mgm.usd) can share them. Cracks that do not
 * reach the skin leave it as it is, unless ShowInnerCracks adds the crack faces of port 2
 * (MGM Tear's output 1, SetCracksConnection). (MGMSkinCut.h.)
 *
 * Under MPI (a mesh split over processes) the first process gathers the pieces and makes
 * the whole skin; the others' outputs are empty.
 *
 * This is the skin of PhysX's deformable skinning and Unreal Chaos Flesh's surface
 * bindings (MGMSkin.h has the maths), and it breaks with the mesh.
 *
 * @sa vtkMGMTear vtkMGMMotionMap vtkMGMMapping
 */
#ifndef vtkMGMSkin_h
#define vtkMGMSkin_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <cstdint> // for std::int64_t
#include <memory>  // for std::unique_ptr
#include <vector>  // for std::vector

class vtkDataSet;
class vtkPointData;
class vtkStaticCellLocator;
class vtkUnstructuredGrid;
namespace mgm
{
struct SkinCut;
namespace vtk
{
namespace skin
{
struct Search;
}
}
}

class MGMFILTERS_EXPORT vtkMGMSkin : public vtkPolyDataAlgorithm
{
public:
  static vtkMGMSkin* New();
  vtkTypeMacro(vtkMGMSkin, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Connect the render surface at rest (port 1). Same as SetInputConnection(1, output).
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// The distance (mesh units) within which a vertex outside every cell binds to the
  /// nearest one. Default -1: 2 % of the rest mesh's diagonal.
  vtkSetMacro(SearchRadius, double);
  vtkGetMacro(SearchRadius, double);
  ///@}

  enum OrphanModes
  {
    ORPHANS_ERROR = 0,  ///< refuse the surface, saying how many and where
    NEAREST_CELL = 1,   ///< bind to the nearest cell, whatever the distance (default)
    ORPHANS_STATIC = 2, ///< stay where they are at rest
  };

  ///@{
  /// What becomes of a vertex beyond SearchRadius of the mesh. Default NearestCell.
  vtkSetClampMacro(Orphans, int, ORPHANS_ERROR, ORPHANS_STATIC);
  vtkGetMacro(Orphans, int);
  void SetOrphansToError() { this->SetOrphans(ORPHANS_ERROR); }
  void SetOrphansToNearestCell() { this->SetOrphans(NEAREST_CELL); }
  void SetOrphansToStatic() { this->SetOrphans(ORPHANS_STATIC); }
  ///@}

  /// Connect MGM Tear's output 1, its fragments' surfaces with MGM_CrackFace (port 2,
  /// optional): the crack faces ShowInnerCracks shows. MGM Mapping connects its own.
  void SetCracksConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

  ///@{
  /// Show the cracks inside the volume, those that do not reach the skin too (partial
  /// cracks, the fragment around them whole: paper 4.3, Figure 11): the crack faces of
  /// port 2 (both sides of each crack), as the mesh moves them, are added to the output
  /// with MGM_SkinMaterial = 1, for a translucent skin to show. Default off: cracks that do
  /// not reach the skin leave it as it is. Needs port 2 (SetCracksConnection).
  vtkSetMacro(ShowInnerCracks, bool);
  vtkGetMacro(ShowInnerCracks, bool);
  vtkBooleanMacro(ShowInnerCracks, bool);
  ///@}

  ///@{
  /// The threads of the parallel loops (OpenMP): 0 (default) as many as allowed.
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// The vertices of each kind at the last binding.
  vtkGetMacro(NumberOfInside, vtkIdType);
  vtkGetMacro(NumberOfProjected, vtkIdType);
  vtkGetMacro(NumberOfOrphans, vtkIdType);
  ///@}

  /// The skin polygons across a crack that could not be cut (three fragments at a corner,
  /// a crack crossing an edge twice): they stretch across it. 0 normally.
  vtkIdType GetNumberOfSpanningPolygons() const;

  /// The number of bindings computed so far (1 while the rest inputs stay the same).
  vtkGetMacro(NumberOfBindings, int);

protected:
  vtkMGMSkin();
  ~vtkMGMSkin() override;

  vtkExecutive* CreateDefaultExecutive() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SearchRadius = -1.0;
  int Orphans = NEAREST_CELL;
  bool ShowInnerCracks = false;
  int NumberOfThreads = 0;
  vtkIdType NumberOfInside = 0;
  vtkIdType NumberOfProjected = 0;
  vtkIdType NumberOfOrphans = 0;
  int NumberOfBindings = 0;

private:
  /// The binding at rest of `surface` in `rest` (the mesh at rest; `mesh` gives the cells'
  /// sources). Throws mgm::Error.
  void Bind(vtkPolyData* surface, vtkUnstructuredGrid* rest, vtkUnstructuredGrid* mesh);
  using Search = mgm::vtk::skin::Search;
  /// The vertices inside a volumetric cell of `rest` (tetrahedra: in the star of their
  /// nearest point; else, or when none holds them, through `locator`, built then).
  void FindInside(vtkUnstructuredGrid* rest,
    const std::vector<std::int64_t>& source,
    Search& found,
    vtkStaticCellLocator* locator);
  /// The others: their nearest cell within `radius` (within `touching`: inside), else
  /// orphans as Orphans says; counted.
  void FindOutside(vtkUnstructuredGrid* rest,
    const std::vector<std::int64_t>& source,
    Search& found,
    vtkStaticCellLocator* locator,
    double radius,
    double touching,
    vtkIdType& projected,
    vtkIdType& orphans,
    vtkIdType& firstOrphan);
  /// The binding against `mesh`'s current cells (after tears: the pieces), at rest `rest`.
  void Resolve(vtkUnstructuredGrid* rest, vtkUnstructuredGrid* mesh);
  /// Where the mesh is torn: the skin polygons across a crack cut along it, their rims
  /// capped (`surface` the skin at rest, `rest` and `mesh` as for Resolve).
  void Cut(vtkPolyData* surface, vtkUnstructuredGrid* rest, vtkUnstructuredGrid* mesh);
  /// The binding of every vertex from the cell `chosen` for it (-1: static), its weights
  /// (`width` per vertex, in the order of the cell's points) and its offset.
  void Assemble(const std::vector<std::int64_t>& chosen,
    const std::vector<double>& weights,
    const std::vector<double>& offsets,
    int width);
  /// The points the cut adds: placed at rest, their data interpolated, bound in their own
  /// fragment (`locator` over `rest`).
  void BindCutPoints(const mgm::SkinCut& cut,
    vtkUnstructuredGrid* rest,
    vtkStaticCellLocator* locator,
    vtkPointData* inPD,
    vtkPointData* outPD);
  /// This frame's skin into `output`.
  void Evaluate(vtkUnstructuredGrid* mesh, vtkPolyData* surface, vtkPolyData* output);
  /// The crack faces (MGM_CrackFace) of `crackFaces` appended to `output`. Throws mgm::Error.
  void AppendInnerCracks(vtkDataSet* crackFaces, vtkPolyData* output);

  struct State;
  std::unique_ptr<State> Bound;
  vtkMGMSkin(const vtkMGMSkin&) = delete;
  void operator=(const vtkMGMSkin&) = delete;
};

#endif
