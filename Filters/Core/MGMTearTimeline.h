// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMTearTimeline.h
 * @brief The tearing of paper 4.3 over time: a mesh that tears step after step, and
 * stays torn.
 *
 * A TearTimeline starts from the rest shape (Reset) and advances one time step at a time
 * from plain arrays: the particles of the step, the mesh as the motion map moved it, the
 * links the motion model broke. Each step
 * 1. places the points: a point whose particles a tear changed moves by the motion
 *    function of 4.2 built for its new association (the same function the motion map
 *    used), the others where the motion map put their source point;
 * 2. finds the events (particle pairs or mesh edges past a threshold, broken links);
 * 3. tears for the most severe ones not handled yet, at most MaximumTearsPerStep, planned
 *    so that events that separate two pieces cut once across the whole frontier
 *    (PlanTears, TearingMesh::Tear);
 * 4. from then on moves the changed points by their own side's particles.
 * Checkpoints let a jump in time, back or forward, start from the nearest earlier one
 * rather than from the first step or the current one. Checkpoints between two tears share
 * one copy of the mesh (only a tear changes it) and keep the step's state alone, so they
 * are kept at every step while they fit the checkpoint memory (then every other one, and
 * so on); going
 * to one of them when no tear lies between is a copy of that state only.
 *
 * @sa TearingMesh PlanTears MotionFunction
 */
#ifndef MGMTearTimeline_h
#define MGMTearTimeline_h

#include "MGMMotionMap.h"
#include "MGMTear.h"
#include "MGMTearPieces.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mgm
{
/// The events that tear, and how many per step (vtkMGMTear's settings).
struct TearParameters
{
  bool ParticleEvents = true;       ///< particle pairs against their rest distance
  bool EdgeEvents = false;          ///< mesh edges against their rest length
  bool BrokenLinkEvents = true;     ///< the links the motion model broke
  double ElongationThreshold = 1.5; ///< length / rest length above which it tears; 0: off
  double CompressionThreshold = 0;  ///< length / rest length below which it tears; 0: off
  int MaximumTearsPerStep = 100;    ///< the most severe first; the others wait
  /// With the motion model's links: false makes an event whose particles its intact links
  /// still join wait until they break off, then tear once between the two pieces (no
  /// crack that ends inside the volume); true (default) tears it at once.
  bool PartialCracks = true;
};

/// The motion function's parameters and reference, as the motion map used them.
struct TearMotion
{
  MotionParameters Parameters;
  bool PreviousReference = false; ///< eq. 2: the previous frame, else the rest shape
};

/// One time step's input, every array in the timeline's numbering.
struct TearFrame
{
  double Time = 0;
  const double* Particles = nullptr; ///< xyz per rest particle (missing ones at rest)
  const double* MovedMesh = nullptr; ///< xyz per input point, as the motion map moved it
  /// Broken links as the motion gives them: (particle id A, particle id B, time) triples.
  const double* BrokenLinks = nullptr;
  std::size_t NumberOfBrokenLinks = 0;
  /// The motion model's intact links (rest indices): the pieces the particles make.
  /// Empty: the neighbour pairs not torn.
  std::vector<ParticlePair> IntactLinks;
  /// Shape matching's omega per rest particle, asked only when the motion function is
  /// built; empty function or empty result: every omega is 1.
  std::function<std::vector<double>()> Omega;
};

/// One row of the event log (MGM_TearEvents): an event that tore, with what the tear did
/// (the counts on the first event of each tear, 0 on the others it served).
struct TearRecord
{
  double Time;
  EventKind Kind;
  std::int64_t A, B;                 ///< particle ids, or the edge's points
  std::int64_t ParticleI, ParticleJ; ///< ids of the particles whose frontier tore
  double Ratio;
  Frontier Type;
  std::int64_t SplitCells, InsertedPoints, DuplicatedPoints;
};

/// Where a tear put the points it added and those it changed on an edge: on their edge
/// between its ends at `x` (xyz per point of `mesh`, grown to its points), then each copy
/// where its source is.
void PlaceTornPoints(const TearingMesh& mesh, const TearResult& result, std::vector<double>& x);

class TearTimeline
{
public:
  TearTimeline();
  ~TearTimeline();

  /**
   * Start at the rest shape. `cells` and `restPoints` are the mesh at rest, `movedPoints`
   * where the motion map put it at the first step; `association` holds `width` rest
   * particle indices per point (-1 padded) and `weights` (may be null) their weights;
   * `restParticles` / `restIds` the particles at rest and their ids. Throws mgm::Error.
   *
   * A piece of a mesh split over processes also gives its numbering in the whole mesh
   * (its points' and cells' whole indices, its original cells) and the exchange with the
   * other pieces: from then on every step is collective, each process advances its piece,
   * and the events, the tears' regions and the changed points are traded (MGMTearPieces.h).
   * The piece's source points and cells are then whole indices.
   */
  void Reset(const VolumeCells& cells,
    const std::vector<double>& restPoints,
    const std::vector<double>& movedPoints,
    const std::int64_t* association,
    const double* weights,
    int width,
    const std::vector<double>& restParticles,
    const std::vector<std::int64_t>& restIds,
    const TearMotion& motion,
    const TearPieceNumbering* piece = nullptr,
    TearExchange* exchange = nullptr);

  /// Advance to step `index` (after LastIndex) with that step's frame. Returns the
  /// warnings of this step (each kind is said once per timeline). Throws mgm::Error.
  std::vector<std::string> Advance(int index,
    const TearParameters& parameters,
    const TearFrame& frame);

  /// The step of the current state; -1 before the first Advance or after Forget.
  int LastIndex() const { return this->State.Last; }
  /// Forget the state and the checkpoints: the next step starts from Reset.
  void Forget();
  /// Forget the state, not the checkpoints (the same steps, from the first again).
  void Rewind() { this->State.Last = -1; }
  bool Started() const { return this->Mesh != nullptr; }

  /// Keep the state when LastIndex falls on the checkpoints' spacing, in at most the
  /// checkpoint memory (a piece: at most 16, evenly spaced over `numberOfSteps` steps, the
  /// same on every piece).
  void KeepCheckpoint(int numberOfSteps);
  /// The memory the checkpoints may hold, in bytes (default 1 GiB; 0: none).
  void SetCheckpointMemory(double bytes) { this->CheckpointBudget = bytes; }
  /// Go to the latest checkpoint at or before step `index`; false if there is none. The
  /// later checkpoints stay (the steps replay the same).
  bool RestoreCheckpoint(int index);
  /// The step of the latest checkpoint at or before `index`; -1 if there is none.
  int LatestCheckpoint(int index) const;
  /// A change of the elongation or compression threshold (the other settings as walked):
  /// the steps before the first whose events it changes stay (no ratio of theirs lies
  /// between the two thresholds), the later ones are walked again, from the latest
  /// checkpoint before it. False when the walk must start again (another setting, a
  /// threshold turned on or off, a piece of a split mesh, or the first step changes).
  bool ChangeThresholds(const TearParameters& now);
  /// The first step whose events `now` would change (the number of steps walked: none).
  int FirstStepChangedBy(const TearParameters& now) const;

  const TearingMesh& Torn() const { return *this->Mesh; }
  /// A piece's numbering in the whole mesh (null: the whole mesh).
  const TearPieceNumbering* Piece() const { return this->Numbering.get(); }
  /// xyz per point of the torn mesh at the current step.
  const std::vector<double>& Positions() const { return this->State.Current; }
  const std::vector<TearRecord>& Records() const { return this->State.Log; }
  /// (record, original cell index) for every cell each tear split or unsewed.
  const std::vector<std::pair<std::int64_t, std::int64_t>>& RecordCells() const
  {
    return this->State.LogCells;
  }
  /// Changes whenever the cells change (a tear, a reset, a checkpoint restored).
  int TopologyVersion() const { return this->Version; }
  /// What names the mesh's state along the walk: (the walk since the inputs last changed,
  /// the tears since its first step). Equal states have equal meshes (the steps replay the
  /// same), whatever steps went between.
  std::pair<int, std::size_t> MeshState() const { return { this->Generation, this->Edits }; }
  /// The id of rest particle `index`.
  std::int64_t IdOf(std::int64_t index) const { return this->RestIds[index]; }

private:
  /// Everything a checkpoint keeps but the mesh.
  struct Kept
  {
    int Last = -1;
    std::set<std::pair<std::int64_t, std::int64_t>> Handled;
    std::vector<TearRecord> Log;
    std::vector<std::pair<std::int64_t, std::int64_t>> LogCells;
    bool WarnedLimit = false, WarnedNoCells = false, WarnedUnknownLink = false;
    bool FunctionBuilt = false;
    std::vector<std::int64_t> ChangedPoints;
    std::vector<double> BuildOmega, Current, PreviousPositions, PreviousParticles;
  };

  void MoveChangedPoints(const TearFrame& frame);
  void CollectEvents(const TearParameters& parameters,
    const TearFrame& frame,
    std::vector<TearEvent>& events,
    std::vector<std::string>& warnings);
  void LogTear(const TearFrame& frame,
    const TearPlan& plan,
    const std::vector<TearEvent>& chosen,
    const TearResult& result,
    std::vector<std::string>& warnings);

  /// The piece's changed points, all pieces' merged: whole index, reference, particles.
  void GatherChangedPoints(const std::vector<double>& reference,
    std::vector<std::int64_t>& whole,
    std::vector<double>& nodes,
    std::vector<std::int64_t>& ids) const;
  /// The input point (MovedMesh) of each point's source point, for the points added since.
  void MapSourcePoints();
  /// A piece's edge events: every piece's, by whole index, each edge once.
  void GatherEdgeEvents(std::vector<TearEvent>& edges) const;

  std::unique_ptr<TearingMesh> Mesh;
  std::unique_ptr<TearPieceNumbering> Numbering; ///< a piece's (null: the whole mesh)
  TearExchange* Exchange = nullptr;
  std::vector<std::int64_t> SourceInput; ///< per point: its source point's input point
  /// A piece's: the changed points of all pieces (whole index, reference) the motion
  /// function was built on
  std::vector<std::int64_t> ChangedWhole;
  std::vector<double> ChangedNodes;
  int RegionRings = 1; ///< a piece's: the rings its last tears' region needed
  std::vector<double> RestParticles;
  std::vector<std::int64_t> RestIds;
  std::unordered_map<std::int64_t, std::int64_t> RestIndex; ///< id -> rest index
  TearMotion Motion;
  std::vector<ParticlePair> Pairs;
  MotionFunction Function;
  bool UseBuildOmega = false; ///< rebuild Function with BuildOmega (after a checkpoint)
  int Version = 0;
  Kept State; ///< what a checkpoint keeps, with the mesh
  /// Per step walked: how near the thresholds its ratios came, and its events' kinds
  struct StepMargins
  {
    EventMargins Ratios;
    bool Elongations = false, Compressions = false;
  };
  std::vector<StepMargins> Margins;
  TearParameters Walked; ///< the settings of the steps walked
  /// The tears the mesh has had since Reset (a checkpoint with as many has the same mesh)
  std::size_t Edits = 0;
  int Generation = 0; ///< one more at each Forget
  struct Checkpoint
  {
    std::shared_ptr<const TearingMesh> Mesh; ///< shared by the checkpoints of one Edits
    std::size_t Edits = 0;
    Kept State;
    TearPieceNumbering Numbering;
  };
  std::vector<Checkpoint> Checkpoints; ///< ascending step
  int CheckpointSpacing = 1;           ///< a checkpoint every this many steps
  double CheckpointBudget = 1024.0 * 1024 * 1024;
  /// The bytes the checkpoints hold (each mesh once) with `extra` more of state.
  double CheckpointBytes(double meshBytes, double stateBytes) const;
};
} // namespace mgm

#endif
