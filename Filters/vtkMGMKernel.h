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
 * Kernels are open: a subclass from another library or plugin overrides
 * EvaluateFunction (and IsDecreasing when it decreases) and leaves GetFunction to return
 * CUSTOM; every method that takes a kernel then uses it. The function is evaluated only
 * where coefficients are built (at rest, or at the reference frame), from several threads
 * at once: it must be thread-safe (const, no state changed). The motion map hands the
 * kernel to the tear beside its output (vtkMGMMotionMap::KERNEL()).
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

  /// GetFunction of a kernel that the core does not know (mgm::KernelType::Custom).
  static constexpr int CUSTOM = 6;

  /// The function, for the core: an mgm::KernelType value for the built-in kernels,
  /// CUSTOM (default) for a kernel that overrides EvaluateFunction.
  virtual int GetFunction() const { return CUSTOM; }

  /// phi(r) for this kernel and shape parameter: the core's own evaluation for a built-in
  /// kernel; a custom kernel overrides it (thread-safe).
  virtual double EvaluateFunction(double r) const;

  /// Whether phi decreases on [0, inf) (the weighted mean needs it). Built-in kernels
  /// say it; a custom kernel that decreases overrides it. Default false.
  virtual bool IsDecreasing() const;

  /// Same as EvaluateFunction.
  double Evaluate(double r) const { return this->EvaluateFunction(r); }

protected:
  vtkMGMKernel() = default;
  ~vtkMGMKernel() override = default;
  double ShapeParameter = 1.0;

private:
  vtkMGMKernel(const vtkMGMKernel&) = delete;
  void operator=(const vtkMGMKernel&) = delete;
};

#endif
