// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMRootFinder.h
 * @brief The roots of every particle's flood (paper 4.1.1, "initial relationship"): the
 * nearest node, the k nearest nodes, or the nodes of the volume that holds the particle.
 *
 * The locators are built once per mesh and node dimension, at need (the first search for
 * a few particles scans the nodes instead: the same nodes, found sooner). Every choice
 * depends on the geometry only (equally near nodes: first in x, y, z order; a particle on
 * a face shared by volumes: vtkMGMEnclosingVolume's), so one process and the pieces of a
 * split mesh choose alike.
 */
#ifndef vtkMGMRootFinder_h
#define vtkMGMRootFinder_h

#include "MGMTopologicalFlood.h" // FloodRoot
#include "vtkMGMEnclosingVolume.h"
#include "vtkMGMMeshTopology.h"
#include "vtkMGMPipelineHelpers.h" // Particles

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkStaticPointLocator.h>

#include <cstdint>
#include <memory>
#include <vector>

class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
class RootFinder
{
public:
  RootFinder(vtkUnstructuredGrid* mesh,
    const MeshTopology& topology,
    const std::vector<double>& nodes,
    int nodeDimension);

  /**
   * The roots of each particle for the flood's RootMode `mode` (vtkMGMFlood's
   * enumeration), weighted by the distance when `hybrid`. Particles in no volume (Enclosing
   * Cell) are listed in `outside` and rooted at their nearest node; `enclosingKeys`, when
   * given, gets per particle the key of its volume (+infinity where none).
   */
  std::vector<std::vector<FloodRoot>> Find(const Particles& particles,
    int mode,
    int numberOfRoots,
    bool hybrid,
    std::vector<std::int64_t>& outside,
    std::vector<double>* enclosingKeys = nullptr);

private:
  /// The k nodes nearest to x; of equally near ones (a regular lattice), those first in
  /// x, y, z order.
  void NearestNodes(const double x[3], vtkIdType k, vtkIdList* nearest);

  vtkUnstructuredGrid* Mesh;
  const MeshTopology& Topology;
  const std::vector<double>& Nodes; ///< node positions
  int NodeDimension;
  vtkSmartPointer<vtkStaticPointLocator> NodeLocator; ///< built at need (see Find)
  std::size_t Searches = 0;                           ///< calls of Find so far
  bool Scan = false; ///< this Find's nearest nodes by a scan of all (NearestPointsByScan)
  std::vector<std::int64_t> VolumeOfCell; ///< empty until an enclosing cell is asked for
  std::unique_ptr<EnclosingVolume> Enclosing;
  vtkNew<vtkIdList> Candidates;
};
} // namespace vtk
} // namespace mgm

#endif
