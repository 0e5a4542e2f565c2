// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMPieces.h
 * @brief A mesh split into pieces over processes (ParaView's MPI engine): what the stages
 * trade so that each piece's result is the whole mesh's, as one process computes it. The
 * topological and hybrid floods: the same K best (particle, weight) pairs per node (paper
 * 4.1.1; the relaxation is MGMFloodAcrossPieces.h's); the filter: the particles inside the
 * volumes around a node, the output's width and the cluster ids (4.1.2) of all pieces.
 *
 * Every call here is collective: every process of the controller makes it, in the same
 * order, the ones with an empty piece too.
 */
#ifndef vtkMGMPieces_h
#define vtkMGMPieces_h

#include "MGMError.h"
#include "MGMTopologicalFlood.h"

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkType.h>

class vtkAlgorithm;
class vtkDataSet;
class vtkInformationVector;
class vtkInformation;
class vtkMultiProcessController;
class vtkPointSet;
class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
/// The processes of an execution split into pieces (more than one piece requested and
/// more than one process), or null: then the piece is the whole mesh.
vtkMultiProcessController* PiecesController(vtkInformation* outputInformation);

/// The bytes this process has received from the others through these functions (as if
/// each collective sent every process's part to every other), since it started.
long long BytesReceived();
/// Count bytes received by a trade of these functions' own (BytesReceived).
void AddBytesReceived(long long bytes);

/// True when the request asks for one of several pieces (with or without processes).
bool RequestsPieces(vtkInformation* outputInformation);

/**
 * What every process of a collective step throws when one of them failed, was aborted, or
 * reached another step (a pipeline or settings that differ between processes): the same
 * message everywhere, naming the process and its cause. Every collective of this file
 * checks first that every process is ready at the same step (`site`: the caller's name),
 * so that an error on one process ends the step on all of them instead of leaving the
 * others waiting. It is no mgm::Error or std::exception: no handler of a stage's own
 * errors takes it for one; vtkMGMStage (or a source's EndSourceStep) ends the step.
 */
class PiecesFailure
{
public:
  PiecesFailure(const std::string& message, bool aborted)
    : Message(message)
    , Aborted(aborted)
  {
  }
  const char* what() const noexcept { return this->Message.c_str(); }
  std::string Message;
  bool Aborted; ///< the user stopped one of the processes
};

/// Collective: returns when every process is ready at step `site`; else throws
/// PiecesFailure on every one. Nothing when `controller` is null.
void Checkpoint(vtkMultiProcessController* controller, const char* site = __builtin_FUNCTION());

/// Collective: this process failed with `message` (`aborted`: the user stopped it). The
/// others learn it at their next collective step; every process throws PiecesFailure.
[[noreturn]] void FailTogether(vtkMultiProcessController* controller,
  const std::string& message,
  bool aborted);

/// Collective: returns when no process has a problem; else every process throws the
/// PiecesFailure of the first with one.
void AgreeOnProblem(vtkMultiProcessController* controller,
  const std::string& problem,
  const char* site = __builtin_FUNCTION());

/// Collective: returns when every process holds the same particles (their number and
/// coordinates, bit for bit; none counts as zero); else every process throws the
/// PiecesFailure that says which differ.
void AgreeOnParticles(vtkMultiProcessController* controller, vtkPointSet* particles);

/// Collective: every process's `mine`, concatenated in process order.
std::vector<double> AllGatherDoubles(vtkMultiProcessController* controller,
  const std::vector<double>& mine,
  const char* site = __builtin_FUNCTION());

/// Collective: every process's `mine`, concatenated in process order.
std::vector<std::int64_t> AllGatherIds(vtkMultiProcessController* controller,
  const std::vector<std::int64_t>& mine,
  const char* site = __builtin_FUNCTION());

/// Collective: the sum of `count` over the processes.
long long SumOverPieces(vtkMultiProcessController* controller,
  std::size_t count,
  const char* site = __builtin_FUNCTION());
///@{
/// Collective: every process gets the first process's data (what a source reads or
/// simulates once for all: the particles every piece needs).
void BroadcastFromFirst(vtkMultiProcessController* controller,
  std::vector<double>& data,
  const char* site = __builtin_FUNCTION());
void BroadcastFromFirst(vtkMultiProcessController* controller,
  std::vector<std::int64_t>& data,
  const char* site = __builtin_FUNCTION());
void BroadcastFromFirst(vtkMultiProcessController* controller,
  std::vector<char>& data,
  const char* site = __builtin_FUNCTION());
void BroadcastFromFirst(vtkMultiProcessController* controller,
  std::string& text,
  const char* site = __builtin_FUNCTION());
///@}
/**
 * What a source does once for all processes (read a file, simulate): `work` runs on the
 * first process (on this one when `controller` is null) and returns empty or what went
 * wrong (`aborted`: the user stopped it); every process gets the first one's message, and
 * when it is empty `share` runs on all of them (collective: it sends the result). Returns
 * the message.
 */
std::string OnFirstForAll(vtkMultiProcessController* controller,
  const std::function<std::string(bool& aborted)>& work,
  const std::function<void()>& share,
  bool& aborted);
/// What a source does when one of its collective steps threw `failure`: report it on the
/// first process only, and leave its outputs empty; returns 0.
int EndSourceStep(vtkAlgorithm* source,
  const PiecesFailure& failure,
  vtkInformationVector* outputVector);

/// What a source does when its work threw `error` (an allocation that failed, ...): report
/// it (`name`: the source's name in messages), and leave its outputs empty; returns 0.
int EndSourceStep(vtkAlgorithm* source,
  const char* name,
  const std::exception& error,
  vtkInformationVector* outputVector);

/// Collective: the pieces (null: none) appended on the first process (null elsewhere).
vtkSmartPointer<vtkUnstructuredGrid> GatherOnFirst(vtkMultiProcessController* controller,
  vtkDataSet* piece);

/// A split mesh without global point ids, numbered (WithGlobalIds), and what from.
struct NumberedMesh
{
  vtkUnstructuredGrid* From = nullptr;
  vtkMTimeType Time = 0;
  vtkSmartPointer<vtkUnstructuredGrid> Mesh;
};

/**
 * Collective: `mesh` itself when every piece with points has global point ids (point
 * data GlobalIds); else the pieces numbered together by vtkGenerateGlobalIds (points and
 * cells; coincident points of different pieces share an id), kept in `numbered` while no
 * piece changes; `generated` says which.
 */
vtkUnstructuredGrid* WithGlobalIds(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* mesh,
  NumberedMesh& numbered,
  bool& generated);

/// A piece's vertices as the other pieces know them.
struct PieceVertices
{
  std::vector<std::int64_t> GlobalIds;                  ///< per local vertex
  std::unordered_map<std::int64_t, std::int64_t> Local; ///< global id -> local vertex
  std::vector<std::int64_t> Shared;                     ///< local vertices other pieces hold too
  std::vector<std::vector<std::int64_t>> SharedWith;    ///< per process: those it holds too
  std::vector<std::int64_t> VolumeGlobalIds; ///< per volume (cell data GlobalIds), if any
  std::unordered_map<std::int64_t, std::int64_t> LocalVolume; ///< global cell id -> local volume
  /// Global ids that name several local vertices at one position (ghost points a ghost
  /// cells generator copied twice): the same point, so their lists are traded as one.
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> Copies;

  /// Calls `f(v)` for every local vertex of global id `id` (none, one, or its copies).
  template<class F>
  void ForEachLocal(std::int64_t id, F f) const
  {
    const auto copies = this->Copies.find(id);
    if (copies != this->Copies.end())
    {
      for (std::int64_t v : copies->second)
      {
        f(v);
      }
      return;
    }
    const auto here = this->Local.find(id);
    if (here != this->Local.end())
    {
      f(here->second);
    }
  }
};

/// Local: the piece's global point ids (point data GlobalIds); empty, or the message. An id
/// given to several points of the piece is refused unless they coincide (then Copies).
std::string ReadGlobalIds(vtkUnstructuredGrid* mesh, PieceVertices& vertices);

/// Local: the global cell ids of the piece's volumes (`cellIds`: the cell of each volume),
/// when the mesh has them (cell data GlobalIds); empty, or the message.
std::string ReadVolumeGlobalIds(vtkUnstructuredGrid* mesh,
  const std::vector<std::int64_t>& cellIds,
  PieceVertices& vertices);

/// Collective: which of the piece's vertices other pieces hold too (Shared also lists the
/// vertices with copies in this piece).
void FindSharedVertices(vtkMultiProcessController* controller, PieceVertices& vertices);

/**
 * Collective: the roots of the whole mesh from each piece's local ones. Nearest vertex (k
 * = 1) or vertices (k): the k nearest of all pieces, kept where the vertex is local.
 * Enclosing cell (`enclosing`): a particle's volume is the one of the piece whose volume
 * holding it has the first centroid in x, y, z order (`enclosingKeys`: per particle, the
 * centroid of the local volume holding it, +infinity where none), as on one process; a
 * particle in no piece's volume gets the nearest vertex of all (`outside` lists the local
 * ones on input, the ones of no piece on output). `positions`: the local nodes (vertices
 * or volumes), `nodeGlobalIds` their global ids, `localNodes` the inverse.
 */
void GlobalRoots(vtkMultiProcessController* controller,
  const std::vector<std::int64_t>& nodeGlobalIds,
  const std::unordered_map<std::int64_t, std::int64_t>& localNodes,
  const std::vector<double>& positions,
  const std::vector<double>& particles,
  bool enclosing,
  int k,
  bool hybrid,
  const std::vector<double>& enclosingKeys,
  std::vector<std::vector<FloodRoot>>& roots,
  std::vector<std::int64_t>& outside);

/**
 * Collective: for every particle, which piece's enclosing volume wins (`keys`: 3 per
 * particle, the centroid of the local volume holding it, +infinity where none, as
 * EnclosingVolume gives them): 1 where this piece's key comes first in x, y, z order, 0
 * where another's, -1 where no piece has a volume holding the particle.
 */
std::vector<int> FirstVolumeOwners(vtkMultiProcessController* controller,
  const std::vector<double>& keys);

/// Collective: each shared vertex's list (particle indices, per local vertex) becomes the
/// union of the lists of every piece that holds the vertex.
void UniteSharedLists(vtkMultiProcessController* controller,
  const PieceVertices& vertices,
  std::vector<std::vector<std::int64_t>>& lists);

/**
 * Collective: cluster ids over all pieces (MGM Filter, 4.1.2): nodes whose kept particle
 * sets are equal share an id; the distinct sets of every piece, in ascending order, are
 * numbered from 0, as mgm::LabelClusters numbers those of one piece. Returns the count.
 */
std::int64_t LabelClustersOfAllPieces(vtkMultiProcessController* controller,
  const std::int64_t* ids,
  std::size_t numberOfNodes,
  int width,
  std::int64_t* clusters);

/// For volume nodes: what the trade needs of the piece's volumes (null: vertex nodes).
struct PieceVolumes
{
  const VolumeCells* Cells = nullptr;
  int ArcDimension = 2;                           ///< volumes adjacent through (0, 1, 2)
  const std::vector<double>* Centroids = nullptr; ///< the volumes' positions
  bool ArcLengths = false; ///< hybrid, arcs are the centroids' distances (else 1, or means)
  const std::vector<double>* ArcValues = nullptr; ///< per volume: arcs are their means
};

/**
 * Collective: floods the piece's graph from `roots`, trades the lists of the nodes other
 * pieces touch (shared vertices; for `volumes`, the volumes on the piece's border, by the
 * sub-cells they touch) and floods again with what improves a list as extra roots (added
 * to `roots`), until no list changes anywhere. Returns the number of floods.
 */
int FloodAcrossPieces(vtkMultiProcessController* controller,
  const PieceVertices& vertices,
  const PieceVolumes* volumes,
  const Graph& graph,
  const FloodCosts& costs,
  const FloodParameters& parameters,
  std::vector<std::vector<FloodRoot>>& roots,
  std::int64_t* ids,
  double* weights);
} // namespace vtk
} // namespace mgm

#endif
