// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMPipelineHelpers.h
 * @brief Private helpers shared by the vtkMGM* stages (not wrapped, not installed).
 *
 * Raw-array extraction of particles and meshes, the rest-particle table that Flood
 * writes to its output's field data for the later stages, and the time-step rules of
 * DESIGN.md: Flood and Filter read the first time step, MotionMap the requested one.
 */
#ifndef vtkMGMPipelineHelpers_h
#define vtkMGMPipelineHelpers_h

#include "MGMStageRecord.h"
#include "vtkSmartPointer.h" // for the locator
#include "vtkType.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

class vtkAbstractArray;
class vtkAlgorithm;
class vtkDataArray;
class vtkDoubleArray;
class vtkIdTypeArray;
class vtkMGMKernel;
class vtkDataSet;
class vtkFieldData;
class vtkInformation;
class vtkInformationVector;
class vtkPointSet;
class vtkPoints;
class vtkStaticPointLocator;
class vtkUnstructuredGrid;

namespace mgm
{
namespace vtk
{
/// Names of the arrays the stages exchange (DESIGN.md: part of the API).
constexpr const char* FloodIdsName = "MGM_FloodIds";
constexpr const char* FloodWeightsName = "MGM_FloodWeights";
constexpr const char* ParticleWeightName = "MGM_ParticleWeight";
constexpr const char* ParticleIdsName = "MGM_ParticleIds";
constexpr const char* WeightsName = "MGM_Weights";
constexpr const char* ClusterName = "MGM_Cluster";
constexpr const char* DisplacementName = "MGM_Displacement";
constexpr const char* RestParticlesName = "MGM_RestParticles";
constexpr const char* RestParticleIdsName = "MGM_RestParticleIds";
constexpr const char* ParticleIdArrayName = "ParticleId";
constexpr const char* MotionParametersName = "MGM_MotionParameters";
constexpr const char* MotionWeightArrayName = "MGM_MotionWeightArray";
constexpr const char* SourcePointIdName = "MGM_SourcePointId";
constexpr const char* SourceCellIdName = "MGM_SourceCellId";
constexpr const char* FragmentName = "MGM_Fragment";
constexpr const char* CrackFaceName = "MGM_CrackFace";
constexpr const char* TearEventsName = "MGM_TearEvents";
constexpr const char* TearEventCellsName = "MGM_TearEventCells";
constexpr const char* BrokenLinksName = "BrokenLinks";

/// How vtkMGMMotionMap moved the mesh (MGMStageRecord.h), in its output's field data so
/// that vtkMGMTear moves the points a tear changes with the same function. Read returns
/// false when the record is absent and throws mgm::Error when it is not valid.
void WriteMotionRecord(const MotionRecord& record, vtkFieldData* fieldData);
bool ReadMotionRecord(vtkFieldData* fieldData, MotionRecord& record);

/// The OpenMP threads of the current execution: at most `threads` (0: unchanged) until
/// the scope ends, then what they were.
class ThreadScope
{
public:
  explicit ThreadScope(int threads);
  ~ThreadScope();
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

private:
  int Previous = 0;
};

/// The core's kernel for a vtkMGMKernel (null: the default gaussian): a built-in one by
/// its type and shape; a custom one through its EvaluateFunction, the kernel kept alive
/// by the returned function.
Kernel CoreKernel(vtkMGMKernel* kernel);

/// Particle positions and ids as raw arrays; ids are the `ParticleId` array or the index.
struct Particles
{
  std::vector<double> Points; ///< xyz interleaved
  std::vector<std::int64_t> Ids;
  bool HasIdArray = false;

  std::size_t Size() const { return Ids.size(); }
  /// index of each id; empty map when ids are indices
  std::unordered_map<std::int64_t, std::int64_t> IndexOfId() const;
};

/**
 * Read positions and ids. Returns an empty string on success, otherwise the message:
 * no particles, a non-finite or overflowing coordinate (naming the particle), a
 * ParticleId array of the wrong shape or with an id that is not an integer >= 0, a
 * repeated id.
 */
std::string ExtractParticles(vtkPointSet* input, const char* role, Particles& particles);

/// Empty, or the message: `array` (called `what`) must have `tuples` tuples and, when
/// `components` > 0, that many components.
std::string CheckArrayShape(vtkAbstractArray* array,
  const std::string& what,
  vtkIdType tuples,
  int components);

/// A one-component id array as int64, read exactly (integer types never through double;
/// floating types must hold integers); every id >= 0.
std::string ReadIds(vtkDataArray* array, const std::string& what, std::vector<std::int64_t>& ids);

/**
 * An association (MGM_FloodIds or MGM_ParticleIds, with its weights when given) as rest
 * indices: checks its shape against `tuples` and every id against the rest particles.
 */
std::string AssociationIndices(vtkIdTypeArray* ids,
  vtkDoubleArray* weights,
  vtkIdType tuples,
  const Particles& rest,
  std::vector<std::int64_t>& indices);

/**
 * For each particle of `current`, its index in `rest` (-1: not at rest): by ParticleId when
 * `current` has the array, else by position. Returns false when neither has ids and their
 * numbers differ (then the positions are matched as far as they go).
 */
bool MatchToRest(const Particles& rest,
  const Particles& current,
  std::vector<std::int64_t>& restIndex);

/// One frame's particles matched to the rest particles, extracted once per execution.
struct ParticleFrame
{
  Particles Current;
  std::vector<std::int64_t> RestIndexOf; ///< the rest index of each current particle, or -1
  bool Matched = false; ///< false: no ParticleId and another number of particles than at rest
  std::vector<double> Aligned; ///< xyz per rest particle (when not Matched, or missing: at rest)
  std::vector<char> Present;   ///< per rest particle: in this frame
};

/// Extract `particles` and match them to `rest`: empty, or ExtractParticles' message.
std::string ExtractFrame(vtkPointSet* particles, const Particles& rest, ParticleFrame& frame);

/**
 * Shape matching's omega (eq. 1) per rest particle from the one-component point array
 * `array` (called `name`) of the frame's particles, 1 where a rest particle is absent.
 * Empty, or the message: the array's shape, or a weight that is not finite and > 0.
 */
std::string ReadOmega(vtkDataArray* array,
  const std::string& name,
  const ParticleFrame& frame,
  std::size_t restSize,
  std::vector<double>& omega);

/// Store the rest particles in field data, and read them back (false when absent).
void WriteRestParticles(const Particles& particles, vtkFieldData* fieldData);
bool ReadRestParticles(vtkFieldData* fieldData, Particles& particles);

/// A point locator over `xyz` (interleaved), built (it keeps its point set alive).
vtkSmartPointer<vtkStaticPointLocator> PointLocator(const std::vector<double>& xyz);

/// The first `n` tuples of a 3-component array as doubles, interleaved, into `xyz` (double
/// and float arrays copied at once).
void CopyTuples3(vtkDataArray* data, vtkIdType n, std::vector<double>& xyz);

/// Points as doubles, xyz interleaved (double and float arrays copied at once).
void CopyPoints(vtkPoints* points, std::vector<double>& xyz);

/// Mesh points as doubles; empty string or the message naming a non-finite point.
std::string ExtractPoints(vtkPointSet* mesh, std::vector<double>& points);

/// Empty string when the mesh has at least one volumetric cell, else what is wrong.
std::string CheckVolumetricMesh(vtkUnstructuredGrid* mesh);

/// An array name as a setter takes it: ParaView's "(none)" choice (the none_string of
/// the array lists of the plugin's XML) means no array, as the empty name does.
inline const char* ArrayName(const char* name)
{
  return name && std::strcmp(name, "(none)") == 0 ? "" : name;
}

/// Copy TIME_STEPS and TIME_RANGE from an input's information to an output's (or remove
/// them there when the input has none).
void CopyTimeSteps(vtkInformation* from, vtkInformation* to);

/// The time asked of an output: its UPDATE_TIME_STEP, else the input's first time step
/// (0 when the input is not temporal).
double RequestedTime(vtkInformation* outInfo, vtkInformation* inputInfo);

/// The information of the output port a request came from (ParaView updates each port of
/// a filter in turn), or of port 0 when it names none.
vtkInformation* RequestedOutput(vtkInformation* request, vtkInformationVector* outputVector);

/// First of the input's TIME_STEPS; false when the input is not temporal.
bool FirstTimeStep(vtkInformation* inputInfo, double& time);

/// The time step of the input's TIME_STEPS that time t shows: the last step <= t,
/// the first step when t is before it. False when the input is not temporal.
bool SnapToTimeStep(vtkInformation* inputInfo, double t, double& step);

/// Empty, or the message when the time asked of an output (UPDATE_TIME_STEP) is NaN.
std::string CheckRequestedTime(vtkInformation* outInfo);

/// The DATA_TIME_STEP of the data an input port received; false when it carries none.
bool ReceivedTimeStep(vtkInformation* inputInfo, double& time);

enum class TimeCheck
{
  Ready,    ///< the particles are at the wanted time (or not temporal): compute
  AskAgain, ///< CONTINUE_EXECUTING was set: return 1 and wait for the next pass
  Failed,   ///< still the wrong time after a second pass: report an error
};

/**
 * The shared-source rule of DESIGN.md: one particle source feeds Flood (first time step)
 * and MotionMap (time t) through one output port holding a single UPDATE_TIME_STEP, so a
 * stage may receive the particles of another stage's time. This compares the received
 * DATA_TIME_STEP with `wanted` and, when they differ, asks the executive for one more
 * pass (by then the other stage is up to date and no longer interferes).
 * `passes` counts the passes of the current request; it is reset when Ready or Failed.
 */
TimeCheck CheckReceivedTime(vtkInformation* request,
  vtkInformation* inputInfo,
  double wanted,
  int& passes);

/// The stages that read the rest shape (Flood, Filter): their output carries no time.
void RemoveTimeSteps(vtkInformationVector* outputVector);

/// ...they ask the mesh (port 0) for no time, the particles (port 1) for their first step.
void RequestRestParticles(vtkInformationVector** inputVector);

} // namespace vtk
} // namespace mgm

#endif
