// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMFlood
 * @brief   Weighting step of the geometrical mapping (paper 4.1.1).
 *
 * Gives every (node, particle) pair a weight and keeps the K best particles of each node.
 * Nodes are the mesh vertices. The geometric metric weighs a pair by the Euclidean
 * distance between the vertex and the particle at rest (the particles' first time step).
 *
 * Port 0: the volumetric mesh (vtkUnstructuredGrid). Port 1: the particles (any
 * vtkPointSet, temporal or not; optional point array `ParticleId`).
 *
 * Output: the mesh with point arrays `MGM_FloodIds` (K components: ParticleId values,
 * ascending by weight, -1 padded) and `MGM_FloodWeights` (K components, -1 padded), and
 * field arrays `MGM_RestParticles` / `MGM_RestParticleIds` (the rest shape the later
 * stages measure displacements from). The output carries no TIME_STEPS: moving in time
 * never re-executes the flood.
 *
 * @sa vtkMGMFilter vtkMGMMotionMap
 */
#ifndef vtkMGMFlood_h
#define vtkMGMFlood_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class MGMFILTERS_EXPORT vtkMGMFlood : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMGMFlood* New();
  vtkTypeMacro(vtkMGMFlood, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MetricType
  {
    GEOMETRIC = 0, ///< Euclidean distance vertex -> particle at rest
  };

  ///@{
  /// The weight of a (node, particle) pair. Default GEOMETRIC.
  vtkSetClampMacro(Metric, int, GEOMETRIC, GEOMETRIC);
  vtkGetMacro(Metric, int);
  void SetMetricToGeometric() { this->SetMetric(GEOMETRIC); }
  ///@}

  ///@{
  /// K, the number of best particles kept for each node (early termination, 4.1.2).
  /// Default 8, at least 1.
  vtkSetClampMacro(MaximumNumberOfParticles, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfParticles, int);
  ///@}

  ///@{
  /// Pairs whose weight exceeds the cut-off are not kept (early termination).
  /// Default -1: no cut-off. Units: those of the weight (mesh length units).
  vtkSetMacro(Cutoff, double);
  vtkGetMacro(Cutoff, double);
  ///@}

  /// Connect the particles (port 1). Same as SetInputConnection(1, output).
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkMGMFlood();
  ~vtkMGMFlood() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Metric = GEOMETRIC;
  int MaximumNumberOfParticles = 8;
  double Cutoff = -1.0;

private:
  int Passes = 0;
  vtkMGMFlood(const vtkMGMFlood&) = delete;
  void operator=(const vtkMGMFlood&) = delete;
};

#endif
