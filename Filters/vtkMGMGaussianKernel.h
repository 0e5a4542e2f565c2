// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMGaussianKernel
 * @brief   phi(r) = exp(-(e r)^2): decreasing, local; the paper's Figure 7 first row.
 * @sa vtkMGMKernel vtkMGMMotionMap
 */
#ifndef vtkMGMGaussianKernel_h
#define vtkMGMGaussianKernel_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMKernel.h"

class MGMFILTERS_EXPORT vtkMGMGaussianKernel : public vtkMGMKernel
{
public:
  static vtkMGMGaussianKernel* New();
  vtkTypeMacro(vtkMGMGaussianKernel, vtkMGMKernel);
  int GetFunction() const override;

protected:
  vtkMGMGaussianKernel() = default;
  ~vtkMGMGaussianKernel() override = default;

private:
  vtkMGMGaussianKernel(const vtkMGMGaussianKernel&) = delete;
  void operator=(const vtkMGMGaussianKernel&) = delete;
};

#endif
