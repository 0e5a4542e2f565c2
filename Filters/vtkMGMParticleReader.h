// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMParticleReader
 * @brief   Reads a point-based motion from CSV as a temporal particle source.
 *
 * The file holds one row per particle and frame: time (or frame), particle id, x, y, z,
 * with an optional header naming the columns (see MGMMotionCSV.h). The output is a
 * vtkPolyData of the particles (one vertex cell each) with the point array `ParticleId`,
 * for the time step asked for; TIME_STEPS lists the file's distinct times.
 *
 * A malformed row is reported with its line number and nothing is output.
 * For `.pvd` series of `.vtp`, use ParaView's vtkPVDReader: its output is already a
 * temporal particle source.
 */
#ifndef vtkMGMParticleReader_h
#define vtkMGMParticleReader_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkMultiProcessController;

class MGMFILTERS_EXPORT vtkMGMParticleReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMGMParticleReader* New();
  vtkTypeMacro(vtkMGMParticleReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The CSV file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Under MPI (the global controller has more than one process): the first process reads
   * the file and sends the motion to the others, which do not open it (one read, the same
   * particles on every rank, a file that only the first process sees). Every process must
   * then update the reader together, as ParaView's engine does (pvbatch, pvserver; the
   * plugin turns it on). Default off: a reader updated by one process alone reads alone.
   */
  vtkSetMacro(ReadOnce, bool);
  vtkGetMacro(ReadOnce, bool);
  vtkBooleanMacro(ReadOnce, bool);
  ///@}

  /// 1 when the file looks like a motion CSV (ParaView's reader factory asks).
  int CanReadFile(const char* fileName);

protected:
  /// vtkMGMExecutive: a stopped reading is read again on the next update.
  vtkExecutive* CreateDefaultExecutive() override;
  vtkMGMParticleReader();
  ~vtkMGMParticleReader() override;

  /// Under MPI: a collective step that another process failed ends here, with its message.
  vtkTypeBool ProcessRequest(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool ReadOnce = false;

private:
  /// Read the file into Motion; empty, or what went wrong (`aborted`: the user stopped it).
  std::string Read(bool& aborted);
  /// Collective: the first process's frames, on every process.
  void ShareFrames(vtkMultiProcessController* controller);
  struct Frames;
  std::unique_ptr<Frames> Motion;
  vtkMGMParticleReader(const vtkMGMParticleReader&) = delete;
  void operator=(const vtkMGMParticleReader&) = delete;
};

#endif
