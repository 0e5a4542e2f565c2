// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMInverseMultiquadricKernel
 * @brief   phi(r) = 1 / sqrt(1 + (e r)^2): decreasing.
 * @sa vtkMGMKernel vtkMGMMotionMap
 */
#ifndef vtkMGMInverseMultiquadricKernel_h
#define vtkMGMInverseMultiquadricKernel_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMKernel.h"

class MGMFILTERS_EXPORT vtkMGMInverseMultiquadricKernel : public vtkMGMKernel
{
public:
  static vtkMGMInverseMultiquadricKernel* New();
  vtkTypeMacro(vtkMGMInverseMultiquadricKernel, vtkMGMKernel);
  int GetFunction() const override;

protected:
  vtkMGMInverseMultiquadricKernel() = default;
  ~vtkMGMInverseMultiquadricKernel() override = default;

private:
  vtkMGMInverseMultiquadricKernel(const vtkMGMInverseMultiquadricKernel&) = delete;
  void operator=(const vtkMGMInverseMultiquadricKernel&) = delete;
};

#endif
