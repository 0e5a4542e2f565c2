// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMTetrahedralize
 * @brief   Fills a closed triangle surface with tetrahedra (TetGen 1.5).
 *
 * The MGM maps volumetric meshes (paper 3.2). This filter turns a closed surface
 * (vtkPolyData; polygons are triangulated first) into a vtkUnstructuredGrid of
 * tetrahedra whose boundary is the surface. Self-intersecting surfaces are first
 * repaired with CGAL when RepairSelfIntersections is on.
 *
 * @warning TetGen is AGPL-3.0; the README says how it combines with MGM's GPL-3.0-or-later.
 */
#ifndef vtkMGMTetrahedralize_h
#define vtkMGMTetrahedralize_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <string> // for std::string

class vtkPolyData;

class MGMFILTERS_EXPORT vtkMGMTetrahedralize : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMGMTetrahedralize* New();
  vtkTypeMacro(vtkMGMTetrahedralize, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Quality bound: the largest radius-edge ratio of a tetrahedron (TetGen -q).
  /// Default 1.4; 0 turns quality refinement off (fewest tetrahedra). Valid: 0 or >= 1.
  vtkSetClampMacro(RadiusEdgeRatio, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}

  ///@{
  /// Largest tetrahedron volume (TetGen -a), in the surface's units cubed.
  /// Default 0: no bound.
  vtkSetClampMacro(MaximumVolume, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumVolume, double);
  ///@}

  ///@{
  /// Keep the boundary exactly the input triangles (TetGen -Y): no point is added on the
  /// surface, so the volume is exactly the enclosed one. Off lets TetGen refine the
  /// boundary too (better-shaped tetrahedra near it). Default on.
  vtkSetMacro(PreserveSurface, bool);
  vtkGetMacro(PreserveSurface, bool);
  vtkBooleanMacro(PreserveSurface, bool);
  ///@}

  ///@{
  /// Repair self-intersecting triangles with CGAL before meshing. Default on.
  vtkSetMacro(RepairSelfIntersections, bool);
  vtkGetMacro(RepairSelfIntersections, bool);
  vtkBooleanMacro(RepairSelfIntersections, bool);
  ///@}

  /// Number of intersecting triangle pairs the last execution repaired.
  vtkGetMacro(NumberOfRepairedIntersections, vtkIdType);

  /// Number of points the last execution merged into others at the same place (a triangle
  /// soup's copies: each surface point is merged with its copies before anything else).
  vtkGetMacro(NumberOfMergedPoints, vtkIdType);

protected:
  /// vtkMGMExecutive: an aborted run is computed again on the next update.
  vtkExecutive* CreateDefaultExecutive() override;
  vtkMGMTetrahedralize() = default;
  ~vtkMGMTetrahedralize() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The surface's points, cells and the settings checked: why not, or empty.
  std::string CheckInput(vtkPolyData* input) const;

  double RadiusEdgeRatio = 1.4;
  double MaximumVolume = 0.0;
  bool PreserveSurface = true;
  bool RepairSelfIntersections = true;
  vtkIdType NumberOfRepairedIntersections = 0;
  vtkIdType NumberOfMergedPoints = 0;

private:
  vtkMGMTetrahedralize(const vtkMGMTetrahedralize&) = delete;
  void operator=(const vtkMGMTetrahedralize&) = delete;
};

#endif
