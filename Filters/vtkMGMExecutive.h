// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkMGMExecutive
 * @brief The executive of the MGM stages: a failed request ends a multi-pass update.
 *
 * The temporal stages walk through time steps one pipeline pass at a time
 * (`CONTINUE_EXECUTING`, the pattern of VTK 9.2's vtkTemporalStatistics). VTK 9.2's
 * vtkStreamingDemandDrivenPipeline loops `while (ContinueExecuting)`, and only a
 * completed RequestData clears that flag: when an upstream stage fails in the middle of
 * such a walk (a NaN position in a later frame), the stage's RequestData is never called
 * again and the update spins forever. This executive clears the flag whenever a data
 * request fails and empties the outputs, so the update returns with the upstream error
 * and an empty output, whatever the stage and however time moves.
 *
 * A stage that the user aborted (ReportProgress) marks the request with ABORTED(): the
 * executive then marks the algorithm modified once its outputs are recorded, so that the
 * next update computes again instead of keeping the empty output.
 *
 * An abort asked after a data request ended (at the executive's last progress event) is
 * cleared: it has nothing left to stop, and must not stop the next update.
 *
 * Every vtkMGM stage and source creates it by default; the ParaView proxies name it in their XML
 * (`executive="vtkMGMExecutive"`), as ParaView otherwise sets its own.
 */
#ifndef vtkMGMExecutive_h
#define vtkMGMExecutive_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkCompositeDataPipeline.h"

class vtkAlgorithm;
class vtkInformationIntegerKey;

class MGMFILTERS_EXPORT vtkMGMExecutive : public vtkCompositeDataPipeline
{
public:
  static vtkMGMExecutive* New();
  vtkTypeMacro(vtkMGMExecutive, vtkCompositeDataPipeline);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkTypeBool ProcessRequest(vtkInformation* request,
    vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;

  /// As vtkExecutive's, without its dump of the request when a request fails: the MGM
  /// algorithm said what went wrong and what to do (and over pieces, the first process
  /// said it for all of them).
  int CallAlgorithm(vtkInformation* request,
    int direction,
    vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;

  /// Set on a request by an algorithm that stopped because the user aborted it.
  static vtkInformationIntegerKey* ABORTED();

  /// What an algorithm does when it stops for an abort: clear the flag and mark `request`
  /// ABORTED, so that the next update computes again.
  static void AcknowledgeAbort(vtkAlgorithm* algorithm, vtkInformation* request);

protected:
  vtkMGMExecutive() = default;
  ~vtkMGMExecutive() override = default;

private:
  vtkMGMExecutive(const vtkMGMExecutive&) = delete;
  void operator=(const vtkMGMExecutive&) = delete;
};

#endif
