// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMShiftedLogKernel
 * @brief   phi(r) = log(1 + (e r)^2): increasing; for RBFs only.
 * @sa vtkMGMKernel vtkMGMMotionMap
 */
#ifndef vtkMGMShiftedLogKernel_h
#define vtkMGMShiftedLogKernel_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMKernel.h"

class MGMFILTERS_EXPORT vtkMGMShiftedLogKernel : public vtkMGMKernel
{
public:
  static vtkMGMShiftedLogKernel* New();
  vtkTypeMacro(vtkMGMShiftedLogKernel, vtkMGMKernel);
  int GetFunction() const override;

protected:
  vtkMGMShiftedLogKernel() = default;
  ~vtkMGMShiftedLogKernel() override = default;

private:
  vtkMGMShiftedLogKernel(const vtkMGMShiftedLogKernel&) = delete;
  void operator=(const vtkMGMShiftedLogKernel&) = delete;
};

#endif
