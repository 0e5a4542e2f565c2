// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMMapping
 * @brief   The whole MGM in one filter: flood, filter, motion map and tear, set by a preset.
 *
 * Mesh on port 0, particles on port 1 (a temporal point set): the moved and torn mesh
 * out, as the chain vtkMGMFlood -> vtkMGMFilter -> vtkMGMMotionMap -> vtkMGMTear gives
 * it (the four stages run inside, on the same inputs, under the same time rules: the
 * flood and the filter compute once from the rest shape and do not run again when only
 * the time changes).
 *
 * The stages are set in three layers, at every update after a change: each stage's own
 * defaults; then Preset, a row of the paper's Table 1 or a setting of Figures 7 and 8
 * (vtkMGMPresets; "Custom", the default, adds nothing); then the overrides below, each
 * -1 ("from the preset") unless set. So a preset fills every parameter it defines, and
 * any of them stays editable: set it here. Tear off skips the tear.
 *
 * @sa vtkMGMPresets vtkMGMFlood vtkMGMFilter vtkMGMMotionMap vtkMGMTear
 */
#ifndef vtkMGMMapping_h
#define vtkMGMMapping_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMSkin.h"       // for vtkNew<vtkMGMSkin>
#include "vtkMGMStage.h"
#include "vtkNew.h" // for vtkNew

#include <array>  // for std::array
#include <string> // for std::string

class vtkMGMFilter;
class vtkMGMFlood;
class vtkMGMKernel;
class vtkMGMMotionMap;
class vtkMGMTear;
class vtkPointSet;

class MGMFILTERS_EXPORT vtkMGMMapping : public vtkMGMStage
{
public:
  static vtkMGMMapping* New();
  vtkTypeMacro(vtkMGMMapping, vtkMGMStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A preset name (vtkMGMPresets), applied once at the next update after it changes.
  /// Default "Custom": none. An unknown name is an error that lists the names.
  vtkSetStringMacro(Preset);
  vtkGetStringMacro(Preset);
  ///@}

  ///@{
  /// The stages inside, to set anything the setters below do not name.
  vtkMGMFlood* GetFloodStage();
  vtkMGMFilter* GetFilterStage();
  vtkMGMMotionMap* GetMotionMapStage();
  vtkMGMTear* GetTearStage();
  ///@}

  ///@{
  /// Overrides of the stages' parameters, applied after the preset at every update:
  /// -1 (the default of each) leaves the parameter to the preset (with "Custom", to the
  /// stage's own default); any other value is the stage's setting (same meaning and range
  /// as the stage's setter; booleans 0 or 1).
  /// vtkMGMFlood: Metric, MaximumNumberOfParticles.
  vtkSetClampMacro(Metric, int, -1, 2);
  vtkGetMacro(Metric, int);
  vtkSetClampMacro(MaximumNumberOfParticles, int, -1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfParticles, int);
  /// vtkMGMFilter: its Mode (FilterMode here), Count, Interval (both bounds >= 0 to
  /// override), RelativeInterval, Unreached.
  vtkSetClampMacro(FilterMode, int, -1, 5);
  vtkGetMacro(FilterMode, int);
  vtkSetClampMacro(Count, int, -1, VTK_INT_MAX);
  vtkGetMacro(Count, int);
  vtkSetVector2Macro(Interval, double);
  vtkGetVector2Macro(Interval, double);
  vtkSetClampMacro(RelativeInterval, int, -1, 1);
  vtkGetMacro(RelativeInterval, int);
  vtkSetClampMacro(Unreached, int, -1, 2);
  vtkGetMacro(Unreached, int);
  /// vtkMGMMotionMap: Method, Kernel (null: the preset's), PolynomialTerm,
  /// ShapeMatchingMode, Beta, Reference.
  vtkSetClampMacro(Method, int, -1, 5);
  vtkGetMacro(Method, int);
  void SetKernel(vtkMGMKernel* kernel);
  vtkGetObjectMacro(Kernel, vtkMGMKernel);
  vtkSetClampMacro(PolynomialTerm, int, -1, 1);
  vtkGetMacro(PolynomialTerm, int);
  vtkSetClampMacro(ShapeMatchingMode, int, -1, 2);
  vtkGetMacro(ShapeMatchingMode, int);
  vtkSetClampMacro(Beta, double, -1.0, 1.0);
  vtkGetMacro(Beta, double);
  vtkSetClampMacro(Reference, int, -1, 1);
  vtkGetMacro(Reference, int);
  /// vtkMGMTear: ParticleEvents, BrokenLinkEvents, EdgeEvents, ElongationThreshold,
  /// CompressionThreshold, MaximumTearsPerStep, PartialCracks.
  vtkSetClampMacro(ParticleEvents, int, -1, 1);
  vtkGetMacro(ParticleEvents, int);
  vtkSetClampMacro(BrokenLinkEvents, int, -1, 1);
  vtkGetMacro(BrokenLinkEvents, int);
  vtkSetClampMacro(EdgeEvents, int, -1, 1);
  vtkGetMacro(EdgeEvents, int);
  vtkSetClampMacro(ElongationThreshold, double, -1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ElongationThreshold, double);
  vtkSetClampMacro(CompressionThreshold, double, -1.0, 1.0);
  vtkGetMacro(CompressionThreshold, double);
  vtkSetClampMacro(MaximumTearsPerStep, int, -1, VTK_INT_MAX);
  vtkGetMacro(MaximumTearsPerStep, int);
  vtkSetClampMacro(PartialCracks, int, -1, 1);
  vtkGetMacro(PartialCracks, int);
  ///@}

  ///@{
  /// MGM Tear's CheckpointMemory (MiB): what its checkpoints of the walk over time may hold,
  /// for scrubbing (default 1024; not a preset's: a setting of this machine).
  vtkSetClampMacro(CheckpointMemory, int, 0, VTK_INT_MAX);
  vtkGetMacro(CheckpointMemory, int);
  ///@}

  ///@{
  /// Whether the tear runs (default on); off: the output is the motion map's.
  vtkSetMacro(Tear, bool);
  vtkGetMacro(Tear, bool);
  vtkBooleanMacro(Tear, bool);
  ///@}

  /// Connect a render surface at rest (port 2, optional): output 1 is then that skin, carried
  /// and torn with the mapped mesh (vtkMGMSkin); without one, output 1 is empty.
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  /// The skin stage inside (its SearchRadius, Orphans, ...).
  vtkMGMSkin* GetSkinStage();

  /// Also the stages' modification times: a change made through GetFloodStage() ... counts.
  vtkMTimeType GetMTime() override;

protected:
  vtkMGMMapping();
  ~vtkMGMMapping() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// An empty piece of a split mesh runs the stages inside too: a topological flood's work
  /// is collective over the processes (the other stages skip their empty pieces).
  bool ExecutesOnEmptyPieces() const override { return true; }

  char* Preset = nullptr;
  bool Tear = true;
  int Metric = -1, MaximumNumberOfParticles = -1;
  int FilterMode = -1, Count = -1, RelativeInterval = -1, Unreached = -1;
  double Interval[2] = { -1.0, -1.0 };
  int Method = -1, PolynomialTerm = -1, ShapeMatchingMode = -1, Reference = -1;
  double Beta = -1.0;
  vtkMGMKernel* Kernel = nullptr;
  int ParticleEvents = -1, BrokenLinkEvents = -1, EdgeEvents = -1, MaximumTearsPerStep = -1;
  int PartialCracks = -1;
  int CheckpointMemory = 1024;
  double ElongationThreshold = -1.0, CompressionThreshold = -1.0;

private:
  vtkNew<vtkMGMFlood> Flood;
  vtkNew<vtkMGMFilter> Selection;
  vtkNew<vtkMGMMotionMap> Motion;
  vtkNew<vtkMGMTear> Tearing;
  vtkNew<vtkMGMSkin> Skin;
  std::string SkinError;       ///< the last error of the skin inside
  vtkMTimeType Configured = 0; ///< the time the stages were last set from here
  double Progress = 0.0;       ///< of the current execution, from the stages inside
  static void ForwardProgress(vtkObject* caller, unsigned long, void* clientData, void*);
  /// Set the stages: their own defaults, then the preset, then the overrides.
  void ConfigureStages();
  /// The rest particles (the producer's first time step), for a preset's spacing.
  vtkPointSet* RestParticles();
  /// Update `stage` at time t, for this execution's piece; false (the error reported) when
  /// it fails.
  bool UpdateStage(vtkMGMStage* stage, double t, const char* what);
  int Piece = 0, NumberOfPieces = 1, GhostLevels = 0; ///< of the current execution's request
  /// Flood, Selection, Motion, Tearing: the chain in order.
  std::array<vtkMGMStage*, 4> Stages() const;

  vtkMGMMapping(const vtkMGMMapping&) = delete;
  void operator=(const vtkMGMMapping&) = delete;
};

#endif
