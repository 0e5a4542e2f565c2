// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMParticleWriter
 * @brief   Writes every time step of a particle motion to CSV or to a .pvd series.
 *
 * Connect a temporal particle source (vtkMGMMassInteractionSource, vtkMGMParticleReader,
 * ParaView's .pvd reader, ...) and call Write(). A FileName ending in `.csv` gives one
 * `time,id,x,y,z` row per particle and frame with 17 significant digits, so that
 * vtkMGMParticleReader reads back exactly the same numbers; `.pvd` gives one `.vtp` per
 * frame beside it (all point arrays kept) and the collection that lists them.
 *
 * Under MPI (a global controller of several processes), every process has the whole
 * motion: call Write() on all of them (it updates the input on each); the first one
 * writes the files and the others return its result, so the files are written once.
 */
#ifndef vtkMGMParticleWriter_h
#define vtkMGMParticleWriter_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

class MGMFILTERS_EXPORT vtkMGMParticleWriter : public vtkAlgorithm
{
public:
  static vtkMGMParticleWriter* New();
  vtkTypeMacro(vtkMGMParticleWriter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write: `.csv` or `.pvd`.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Write all the input's time steps (or its one frame when it is not temporal).
  /// Returns 1 on success; on failure 0, with an error message, and no file written.
  int Write();

protected:
  vtkMGMParticleWriter();
  ~vtkMGMParticleWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;

private:
  vtkMGMParticleWriter(const vtkMGMParticleWriter&) = delete;
  void operator=(const vtkMGMParticleWriter&) = delete;
};

#endif
