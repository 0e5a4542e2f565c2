// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMInverseQuadraticKernel
 * @brief   phi(r) = 1 / (1 + (e r)^2): decreasing.
 * @sa vtkMGMKernel vtkMGMMotionMap
 */
#ifndef vtkMGMInverseQuadraticKernel_h
#define vtkMGMInverseQuadraticKernel_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMKernel.h"

class MGMFILTERS_EXPORT vtkMGMInverseQuadraticKernel : public vtkMGMKernel
{
public:
  static vtkMGMInverseQuadraticKernel* New();
  vtkTypeMacro(vtkMGMInverseQuadraticKernel, vtkMGMKernel);
  int GetFunction() const override;

protected:
  vtkMGMInverseQuadraticKernel() = default;
  ~vtkMGMInverseQuadraticKernel() override = default;

private:
  vtkMGMInverseQuadraticKernel(const vtkMGMInverseQuadraticKernel&) = delete;
  void operator=(const vtkMGMInverseQuadraticKernel&) = delete;
};

#endif
