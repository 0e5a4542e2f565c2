// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMMotionMap
 * @brief   Motion mapping: moves the mesh vertices by their particles (paper 4.2).
 *
 * Each vertex follows the displacement of the particles the geometrical mapping gave it
 * (`MGM_ParticleIds` from vtkMGMFilter, else `MGM_FloodIds` from vtkMGMFlood), measured
 * from the initial frame (the rest shape Flood recorded): x^t = x^0 + D.
 *  - TRANSLATION: D is the displacement of the first (best) particle: each vertex moves
 *    as a translating rigid block (4.2, one particle).
 *  - MEAN: D is the mean displacement of the vertex's particles (eq. 3); with one
 *    particle per vertex this is the "direct mapping" of Table 1.
 *
 * Port 0: the output of vtkMGMFilter (or vtkMGMFlood). Port 1: the particles, a temporal
 * source. The output reports the particles' TIME_STEPS and shows the frame of the
 * requested time (the last time step at or before it). Particles are matched to the rest
 * shape by their `ParticleId` point array, else by index.
 *
 * Output: the moved mesh with every input array, plus `MGM_Displacement` (point data).
 *
 * @sa vtkMGMFlood vtkMGMFilter
 */
#ifndef vtkMGMMotionMap_h
#define vtkMGMMotionMap_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class MGMFILTERS_EXPORT vtkMGMMotionMap : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMGMMotionMap* New();
  vtkTypeMacro(vtkMGMMotionMap, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    TRANSLATION = 0,
    MEAN = 1,
  };
  enum ReferenceType
  {
    INITIAL = 0, ///< displacements from the rest shape (first time step)
  };

  ///@{
  /// How the particles' displacements move a vertex. Default MEAN.
  vtkSetClampMacro(Method, int, TRANSLATION, MEAN);
  vtkGetMacro(Method, int);
  void SetMethodToTranslation() { this->SetMethod(TRANSLATION); }
  void SetMethodToMean() { this->SetMethod(MEAN); }
  ///@}

  ///@{
  /// The frame displacements are measured from. Default INITIAL.
  vtkSetClampMacro(Reference, int, INITIAL, INITIAL);
  vtkGetMacro(Reference, int);
  void SetReferenceToInitial() { this->SetReference(INITIAL); }
  ///@}

  /// Connect the particles (port 1). Same as SetInputConnection(1, output).
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkMGMMotionMap();
  ~vtkMGMMotionMap() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = MEAN;
  int Reference = INITIAL;

private:
  int Passes = 0;
  double RequestedStep = 0.0;
  vtkMGMMotionMap(const vtkMGMMotionMap&) = delete;
  void operator=(const vtkMGMMotionMap&) = delete;
};

#endif
