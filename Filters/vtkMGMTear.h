// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMTear
 * @brief   Topological mapping: the mesh tears, splits and fractures where the motion
 *          says so (paper 4.3).
 *
 * At every time step, in order, the filter looks for events:
 *  - particle events: a pair of particles whose influence areas meet or touch, stretched
 *    beyond ElongationThreshold (length / rest length) or compressed under
 *    CompressionThreshold;
 *  - edge events: the same measures on the edges of the deformed mesh (the event's
 *    particles are the first ones that each end of the edge has and the other lacks);
 *  - broken links: the `BrokenLinks` field array of the particles (particle A, particle
 *    B, time of the break), as vtkMGMMassInteractionSource writes it.
 * Each event names the frontier between the two particles' influence areas, which is
 * classified (well-defined through shared points or between points; ill-defined,
 * remapped locally: overlapping areas to the nearer of the two particles at rest, areas
 * that do not meet grown by a local flood until they do) and torn: cells across it
 * are split in two (through edges only or through vertices, Figure 6), the faces between
 * the two sides unsewn (Figure 4), and each side keeps only its own particle, so from then
 * on it moves with its side. Tears persist: the state is carried from one time step to the
 * next; asking for an earlier time recomputes from the nearest earlier step kept (at most
 * 16, evenly spaced, within 256 MiB) or from the first step, so scrubbing time gives
 * the same output for the same time, and any parameter change upstream or here starts
 * again. At most MaximumTearsPerStep events tear per time step (most severe first; the
 * others wait for the next steps, with a warning).
 *
 * Points whose particles changed are moved by the same motion function as vtkMGMMotionMap
 * (which records it in its output, `MGM_MotionParameters`); the other points keep the
 * motion map's positions.
 *
 * Port 0: the output of vtkMGMMotionMap. Port 1: the particles (the same temporal source).
 *
 * Output 0: the torn mesh (volumetric cells; pieces of split cells are tetrahedra or
 * polyhedra) with the input's arrays, the updated association (`MGM_ParticleIds` /
 * `MGM_Weights`, or the flood's), `MGM_Displacement`, `MGM_SourcePointId` (the input point
 * each point copies; -1 for points inserted on edges), cell data `MGM_SourceCellId` and
 * `MGM_Fragment` (pieces connected through faces), field data `MGM_TearEvents` (one tuple
 * per event handled: time, kind, A, B, particle i, particle j, ratio, frontier type, cells
 * split, points inserted, points duplicated) and `MGM_TearEventCells` (event index, input
 * cell id of every cell it touched).
 * Output 1: the surface of every fragment (polygons), crack faces included and marked by
 * cell data `MGM_CrackFace`, with `MGM_Fragment`: what renders inner fractures.
 *
 * Under MPI, each process tears its piece of a mesh split over processes
 * (vtkMGMTearPieces.h, MGMTearPieces.h): no process gathers the mesh; the events, the
 * regions the tears visit and the points on the pieces' borders are traded, and the torn
 * pieces, gathered, are the mesh one process tears. The output's points carry their global
 * ids (GlobalIds; a point a tear adds gets a new one after the largest); MGM_SourcePointId
 * gives the source point's global id and MGM_TearEventCells the cells' global numbers (their
 * global cell ids, else their order over the ranks), MGM_SourceCellId the cell of the rank's
 * input; output 1 is each piece's part of the surfaces.
 *
 * @sa vtkMGMMotionMap vtkMGMMassInteractionSource
 */
#ifndef vtkMGMTear_h
#define vtkMGMTear_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMStage.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkDoubleArray;
class vtkFieldData;
class vtkIdTypeArray;
class vtkMultiProcessController;
class vtkPointSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace mgm
{
struct MotionRecord;
struct TearParameters;
namespace vtk
{
struct Particles;
}
}

class MGMFILTERS_EXPORT vtkMGMTear : public vtkMGMStage
{
public:
  static vtkMGMTear* New();
  vtkTypeMacro(vtkMGMTear, vtkMGMStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Measure particle pairs against their rest distance. Default on.
  vtkSetMacro(ParticleEvents, bool);
  vtkGetMacro(ParticleEvents, bool);
  vtkBooleanMacro(ParticleEvents, bool);
  ///@}

  ///@{
  /// Measure the edges of the deformed mesh against their rest length. Default off.
  vtkSetMacro(EdgeEvents, bool);
  vtkGetMacro(EdgeEvents, bool);
  vtkBooleanMacro(EdgeEvents, bool);
  ///@}

  ///@{
  /// Tear where the motion model broke a link (`BrokenLinks` field array). Default on.
  vtkSetMacro(BrokenLinkEvents, bool);
  vtkGetMacro(BrokenLinkEvents, bool);
  vtkBooleanMacro(BrokenLinkEvents, bool);
  ///@}

  ///@{
  /// Length / rest length above which a pair or an edge tears, at least 1 (below, the
  /// mesh would tear at rest: refused); 0 turns elongation off. Default 1.5.
  vtkSetClampMacro(ElongationThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ElongationThreshold, double);
  ///@}

  ///@{
  /// Length / rest length below which a pair or an edge tears (crushing), in [0, 1];
  /// 0 turns compression off (default).
  vtkSetClampMacro(CompressionThreshold, double, 0.0, 1.0);
  vtkGetMacro(CompressionThreshold, double);
  ///@}

  ///@{
  /// With a motion model's links (the particles' lines): on (default), every event tears
  /// at once, a crack that may end inside the volume; off, an event between particles that
  /// intact links still join waits until their pieces break apart, then the two pieces
  /// separate in one cut across their whole frontier (clean fragments from a shattering
  /// motion). Without links, every event tears at once.
  vtkSetMacro(PartialCracks, bool);
  vtkGetMacro(PartialCracks, bool);
  vtkBooleanMacro(PartialCracks, bool);
  ///@}

  ///@{
  /// Events torn per time step at most, the most severe first. Default 100.
  vtkSetClampMacro(MaximumTearsPerStep, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumTearsPerStep, int);
  ///@}

  ///@{
  /// The memory (MiB) the checkpoints of the walk over time may hold: a checkpoint at every
  /// step while they fit (those between two tears share the mesh), then every other one,
  /// and so on. Going back, or forward past one, starts from the checkpoint at or before
  /// the time asked for. Default 1024; 0: none (every jump back walks from the first step).
  vtkSetClampMacro(CheckpointMemory, int, 0, VTK_INT_MAX);
  vtkGetMacro(CheckpointMemory, int);
  ///@}

  /// Of the last time step torn on a piece of a mesh split over processes: the bytes this
  /// process received from the others (the whole mesh at a walk's first step, then the
  /// moved points). 0 on one process.
  vtkGetMacro(BytesExchanged, double);

protected:
  vtkMGMTear();
  ~vtkMGMTear() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ForgetPartialWork() override;
  /// Every piece of a mesh split over processes takes part: the pieces are torn as one.
  bool ExecutesOnEmptyPieces() const override { return true; }

  bool ParticleEvents = true;
  bool EdgeEvents = false;
  bool BrokenLinkEvents = true;
  double ElongationThreshold = 1.5;
  double CompressionThreshold = 0.0;
  int MaximumTearsPerStep = 100;
  int CheckpointMemory = 1024;
  bool PartialCracks = true;
  double BytesExchanged = 0.0;

private:
  /// One pass of the tear of the mesh, or under MPI (`controller`) of this process's
  /// piece (collective). On failure says why and returns 0.
  int TearPiece(vtkInformation* request,
    vtkUnstructuredGrid* input,
    vtkPointSet* particleSet,
    vtkUnstructuredGrid* output,
    vtkPolyData* surface,
    vtkInformation* outInfo,
    vtkMultiProcessController* controller);
  mgm::TearParameters Parameters() const;
  /// The input's arrays, field data (`fields`) and settings checked; the rest particles and
  /// the motion record read. A problem, or empty.
  std::string CheckInput(vtkUnstructuredGrid* input,
    bool empty,
    vtkFieldData* fields,
    vtkIdTypeArray* association,
    vtkDoubleArray* associationWeights,
    vtkDoubleArray* displacement,
    mgm::vtk::Particles& rest,
    mgm::MotionRecord& motion) const;
  struct State;
  std::unique_ptr<State> Torn;
  vtkMGMTear(const vtkMGMTear&) = delete;
  void operator=(const vtkMGMTear&) = delete;
};

#endif
