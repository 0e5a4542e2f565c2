// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMEnclosingVolume.h
 * @brief The volume of a mesh that holds a point, chosen by the geometry alone.
 *
 * A particle on a face, edge or vertex shared by several volumes lies in each of them; the
 * flood's Enclosing Cell roots (paper 4.1.1) and the filter's Inside Volume mode (4.1.2)
 * take the one whose centroid comes first in x, y, z order. The centroid is summed over
 * the cell's distinct points in x, y, z order too, so the choice (and the key that names
 * it) is the same whatever the cells' and points' numbering: on one process, and on the
 * pieces of a split mesh, which compare their keys.
 */
#ifndef vtkMGMEnclosingVolume_h
#define vtkMGMEnclosingVolume_h

#include <vtkNew.h>
#include <vtkType.h>

class vtkGenericCell;
class vtkIdList;
class vtkStaticCellLocator;
class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
class EnclosingVolume
{
public:
  explicit EnclosingVolume(vtkUnstructuredGrid* mesh);
  ~EnclosingVolume();
  EnclosingVolume(const EnclosingVolume&) = delete;
  EnclosingVolume& operator=(const EnclosingVolume&) = delete;

  /// The volumetric cell holding x (within 1e-9 of the mesh's diagonal), or -1; `key`: its
  /// centroid, the order of the choice (+infinity where none).
  vtkIdType Find(const double x[3], double key[3]);

private:
  vtkUnstructuredGrid* Mesh;
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkIdList> Candidates;
  vtkNew<vtkGenericCell> Cell;
  double Tolerance = 0.0;
};
} // namespace vtk
} // namespace mgm

#endif
