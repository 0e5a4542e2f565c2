// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMFilter
 * @brief   Filtering step of the geometrical mapping (paper 4.1.2).
 *
 * Multiplies the flood's weights by each particle's coefficient (point array
 * `Influence` on the particles, default 1; Figure 3) and keeps, for every node, a subset
 * of the particles: the nearest one (the "one particle per vertex" of Table 1) or the
 * Count best.
 *
 * Port 0: the output of vtkMGMFlood. Port 1 (optional): the particles, read at their
 * first time step for the coefficients.
 *
 * Output: the input plus point arrays `MGM_ParticleIds` (Count components, ParticleId
 * values ascending by scaled weight, -1 padded), `MGM_Weights` (scaled weights, -1
 * padded) and `MGM_Cluster` (nodes with the same particle set share an id, numbered in
 * order of first appearance).
 *
 * @sa vtkMGMFlood vtkMGMMotionMap
 */
#ifndef vtkMGMFilter_h
#define vtkMGMFilter_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class MGMFILTERS_EXPORT vtkMGMFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMGMFilter* New();
  vtkTypeMacro(vtkMGMFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    NEAREST = 0, ///< the particle of minimal weight
    COUNT = 1,   ///< exactly Count particles (fewer where the flood reached fewer)
  };

  ///@{
  /// Which particles each node keeps. Default NEAREST.
  vtkSetClampMacro(Mode, int, NEAREST, COUNT);
  vtkGetMacro(Mode, int);
  void SetModeToNearest() { this->SetMode(NEAREST); }
  void SetModeToCount() { this->SetMode(COUNT); }
  ///@}

  ///@{
  /// K for the COUNT mode; at most the flood's MaximumNumberOfParticles. Default 4.
  vtkSetClampMacro(Count, int, 1, VTK_INT_MAX);
  vtkGetMacro(Count, int);
  ///@}

  ///@{
  /// Name of the particles' point array of coefficients. Default "Influence"; a missing
  /// array means coefficient 1 for every particle.
  vtkSetStringMacro(InfluenceArrayName);
  vtkGetStringMacro(InfluenceArrayName);
  ///@}

  /// Connect the particles (port 1). Same as SetInputConnection(1, output).
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkMGMFilter();
  ~vtkMGMFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = NEAREST;
  int Count = 4;
  char* InfluenceArrayName = nullptr;

private:
  int Passes = 0;
  vtkMGMFilter(const vtkMGMFilter&) = delete;
  void operator=(const vtkMGMFilter&) = delete;
};

#endif
