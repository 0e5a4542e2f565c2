// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkWendlandKernel
 * @brief   Wendland's C2 function phi(r) = (1 - e r)^4 (4 e r + 1) for e r < 1, else 0.
 *
 * Decreasing, with compact support 1 / e: a kernel that MGM does not know, defined outside
 * its module, to show that every method of vtkMGMMotionMap that takes a kernel takes it.
 */
#ifndef vtkWendlandKernel_h
#define vtkWendlandKernel_h

#include "MGMTestingWendlandKernelModule.h" // for export macro
#include "vtkMGMKernel.h"

class MGMTESTINGWENDLANDKERNEL_EXPORT vtkWendlandKernel : public vtkMGMKernel
{
public:
  static vtkWendlandKernel* New();
  vtkTypeMacro(vtkWendlandKernel, vtkMGMKernel);
  double EvaluateFunction(double r) const override;
  bool IsDecreasing() const override { return true; }

protected:
  vtkWendlandKernel() = default;
  ~vtkWendlandKernel() override = default;

private:
  vtkWendlandKernel(const vtkWendlandKernel&) = delete;
  void operator=(const vtkWendlandKernel&) = delete;
};

#endif
