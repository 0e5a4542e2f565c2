// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMStage
 * @brief   The base of the four MGM stages: two ports, the time rules, one error path.
 *
 * Flood, Filter, MotionMap and Tear take the mesh (or the previous stage's output,
 * vtkUnstructuredGrid) on port 0 and the particles (any vtkPointSet, temporal or not) on
 * port 1 (SetSourceConnection). What they share is written here once:
 * - the executive (vtkMGMExecutive: a failed request ends a multi-pass update and leaves
 *   empty outputs);
 * - the time rules of the pipeline (paper 4: the mapping is computed at rest, the motion
 *   at each time). A REST stage (Flood, Filter) reads the particles at their first time
 *   step and its output carries no TIME_STEPS, so moving in time never re-executes it; a
 *   TEMPORAL stage (MotionMap, Tear) reports the particles' time steps on its outputs and
 *   chooses the step it asks for (RequestUpdateExtent);
 * - the shared-source check: one particle source feeds a rest stage at its first step and a
 *   temporal stage at time t through one output port, so a stage may receive the particles
 *   of another stage's time; it then asks for one more pass (InputsArrived);
 * - one error path: an exception from the stage's work (mgm::Error with its message, or
 *   any std::exception such as std::bad_alloc) becomes an error message naming the stage
 *   and an empty output; nothing leaves RequestData;
 * - over pieces (a mesh split over MPI processes), one outcome for all: the processes check
 *   that they hold the same particles, every collective step checks that they are all
 *   ready at the same step, and each execution ends with one more such check; so an error,
 *   an exception or an abort on one process ends the step on every process, the first
 *   reports it once, naming the process and the cause, and none is left waiting;
 * - progress and abort: a stage reports its progress with ReportProgress from its outer
 *   loops; when the user sets the abort flag (ParaView's cancel button, AbortExecuteOn()
 *   from an observer), the next ReportProgress stops the work: the outputs are left
 *   empty, ForgetPartialWork drops what was half done, and the next update recomputes;
 *   the outputs carry vtkMGMExecutive::ABORTED(), so the stages after it stop too
 *   (instead of reporting an empty input), and recompute at the next update.
 * A subclass implements Execute (and, when temporal, RequestUpdateExtent).
 *
 * @sa vtkMGMFlood vtkMGMFilter vtkMGMMotionMap vtkMGMTear vtkMGMExecutive
 */
#ifndef vtkMGMStage_h
#define vtkMGMStage_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <string> // for std::string

class MGMFILTERS_EXPORT vtkMGMStage : public vtkUnstructuredGridAlgorithm
{
public:
  vtkTypeMacro(vtkMGMStage, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Connect the particles (port 1). Same as SetInputConnection(1, output).
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// The threads of the stage's parallel loops (OpenMP): 0 (default) as many as the
  /// process allows (OMP_NUM_THREADS, else all cores), else at most n. Results do not
  /// depend on it.
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// The last error this stage reported, without its name ("" after a success); over
  /// pieces, the message every process agreed on.
  const std::string& GetLastErrorMessage() const { return this->LastError; }

  /// The stage's name in messages ("MGM Flood", ...).
  const char* GetStageName() const { return this->StageName; }

  enum TimeRole
  {
    REST,     ///< reads the particles at their first time step; its output has no time
    TEMPORAL, ///< follows the particles' time steps
  };

protected:
  vtkMGMStage(const char* stageName, TimeRole role, bool particlesOptional = false);
  ~vtkMGMStage() override;

  vtkExecutive* CreateDefaultExecutive() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// REST: remove the time steps from the output; TEMPORAL: copy the particles' time steps
  /// and range to every output port.
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// REST: ask the mesh for no time and the particles for their first time step.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// REST: check that the particles arrived at their first step; then Execute, with every
  /// exception turned into an error message and an empty output.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) final;

  /// The stage's work: 1 on success, 0 after reporting an error (or throw).
  virtual int Execute(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) = 0;

  /**
   * The shared-source check at time step `step` for the particles (port 1) and, when
   * `meshToo` and the mesh is temporal, the moved mesh (port 0): true when the data are at
   * that step; false when the caller must return `result` at once (1: one more pass was
   * asked for; 0: still the wrong time, the error reported).
   */
  bool InputsArrived(vtkInformation* request,
    vtkInformationVector** inputVector,
    double step,
    bool meshToo,
    int& result);

  /// Report `message` as this stage's error ("<StageName>: message").
  void ReportError(const std::string& message);

  /// UpdateProgress(fraction) of this execution, then stop it when the user asked to abort.
  void ReportProgress(double fraction);

  /// True when Execute must run on an empty piece of a split mesh too (its work is
  /// collective over the processes); else such a piece gets empty outputs. Default false.
  virtual bool ExecutesOnEmptyPieces() const { return false; }

  /// After an abort: forget what the stopped execution left half done. Default nothing.
  virtual void ForgetPartialWork() {}

  int NumberOfThreads = 0;

private:
  /// Execute with every exception turned into an error message and an empty output (over
  /// pieces, `aborted` set: an abort and an error are returned as 0, for the processes to
  /// agree on).
  int ExecuteGuarded(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector,
    bool* aborted = nullptr);

  bool Collective = false;  ///< executing a piece together with other processes
  std::string PendingError; ///< over pieces: this process's error, until they agree
  std::string LastError;    ///< GetLastErrorMessage
  const char* StageName;
  TimeRole Role;
  bool ParticlesOptional;
  int Passes[2] = { 0, 0 }; ///< the passes of the current request, per input port
  vtkMGMStage(const vtkMGMStage&) = delete;
  void operator=(const vtkMGMStage&) = delete;
};

#endif
