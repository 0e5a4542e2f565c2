// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMKernel
 * @brief   The radial function phi of the weighted mean (eq. 4) and of RBFs (eq. 7).
 *
 * A small strategy object set on vtkMGMMotionMap with SetKernel(). Subclasses name the
 * function; ShapeParameter (e, in 1 / length units) scales the distance: phi(e r).
 * The weighted mean needs a decreasing kernel (gaussian, inverse quadratic, inverse
 * multiquadric); RBFs take any of them.
 *
 * @sa vtkMGMGaussianKernel vtkMGMShiftedLogKernel vtkMGMMultiquadricKernel
 * vtkMGMInverseQuadraticKernel vtkMGMInverseMultiquadricKernel vtkMGMThinPlateSplineKernel
 */
#ifndef vtkMGMKernel_h
#define vtkMGMKernel_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkObject.h"

class MGMFILTERS_EXPORT vtkMGMKernel : public vtkObject
{
public:
  vtkTypeMacro(vtkMGMKernel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// e in phi(e r), > 0. Default 1.
  vtkSetClampMacro(ShapeParameter, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(ShapeParameter, double);
  ///@}

  /// The function, for the core (an mgm::KernelType value).
  virtual int GetFunction() const = 0;

  /// phi(r) for this kernel and shape parameter (the core's own evaluation).
  double Evaluate(double r) const;

protected:
  vtkMGMKernel() = default;
  ~vtkMGMKernel() override = default;
  double ShapeParameter = 1.0;

private:
  vtkMGMKernel(const vtkMGMKernel&) = delete;
  void operator=(const vtkMGMKernel&) = delete;
};

#endif
