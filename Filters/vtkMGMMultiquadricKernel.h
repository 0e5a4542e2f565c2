// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMMultiquadricKernel
 * @brief   phi(r) = sqrt(1 + (e r)^2): increasing; for RBFs only.
 * @sa vtkMGMKernel vtkMGMMotionMap
 */
#ifndef vtkMGMMultiquadricKernel_h
#define vtkMGMMultiquadricKernel_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMKernel.h"

class MGMFILTERS_EXPORT vtkMGMMultiquadricKernel : public vtkMGMKernel
{
public:
  static vtkMGMMultiquadricKernel* New();
  vtkTypeMacro(vtkMGMMultiquadricKernel, vtkMGMKernel);
  int GetFunction() const override;

protected:
  vtkMGMMultiquadricKernel() = default;
  ~vtkMGMMultiquadricKernel() override = default;

private:
  vtkMGMMultiquadricKernel(const vtkMGMMultiquadricKernel&) = delete;
  void operator=(const vtkMGMMultiquadricKernel&) = delete;
};

#endif
