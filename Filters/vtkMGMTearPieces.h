// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMTearPieces.h
 * @brief Private: the tear (paper 4.3) of a mesh split over processes, on each piece
 * (MGMTearPieces.h): the collectives through a vtkMultiProcessController, and a piece made
 * ready to tear.
 *
 * No process gathers the mesh. Each tears its piece: its own volumes (ghost cells are
 * another piece's), its points named by their global ids (point data GlobalIds; a mesh
 * read whole on one process needs none), its volumes by their global cell ids where every
 * piece has them, else in the order of the processes. The points a tear adds take new ids
 * after the largest, the same on every process that holds them.
 */
#ifndef vtkMGMTearPieces_h
#define vtkMGMTearPieces_h

#include "MGMTearPieces.h"
#include "vtkMGMMeshTopology.h"

#include <string>

class vtkFieldData;
class vtkMultiProcessController;
class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
/// A piece's all-gathers through a controller; the bytes count in BytesReceived.
class ControllerExchange : public mgm::TearExchange
{
public:
  explicit ControllerExchange(vtkMultiProcessController* controller)
    : Controller(controller)
  {
  }
  std::vector<std::int64_t> AllGather(const std::vector<std::int64_t>& mine) override;
  std::vector<double> AllGather(const std::vector<double>& mine) override;

private:
  vtkMultiProcessController* Controller;
};

/// A piece ready to tear: its volumes without the ghost cells (each point named once: a
/// global id given to two points of the piece names the first), and its numbering.
struct TearPieceSetUp
{
  MeshTopology Topology;
  mgm::TearPieceNumbering Numbering;
};

/**
 * Collective: `input`'s piece (`all`: its volumes) made ready to tear. Returns the message,
 * the same on every process (a split mesh without global point ids), or empty.
 */
std::string SetUpTearPiece(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* input,
  const MeshTopology& all,
  TearPieceSetUp& piece);

/// Collective: for a piece without field data (an empty piece), the first piece's with
/// points, into `fields`; the others keep their own.
void ShareFieldData(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* input,
  vtkFieldData* fields);
} // namespace vtk
} // namespace mgm

#endif
