// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMThinPlateSplineKernel
 * @brief   phi(r) = r^2 log r, the thin-plate spline (the paper's Figure 7 'spline' row):
 * increasing, no shape parameter; for RBFs only.
 * @sa vtkMGMKernel vtkMGMMotionMap
 */
#ifndef vtkMGMThinPlateSplineKernel_h
#define vtkMGMThinPlateSplineKernel_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMKernel.h"

class MGMFILTERS_EXPORT vtkMGMThinPlateSplineKernel : public vtkMGMKernel
{
public:
  static vtkMGMThinPlateSplineKernel* New();
  vtkTypeMacro(vtkMGMThinPlateSplineKernel, vtkMGMKernel);
  int GetFunction() const override;

protected:
  vtkMGMThinPlateSplineKernel() = default;
  ~vtkMGMThinPlateSplineKernel() override = default;

private:
  vtkMGMThinPlateSplineKernel(const vtkMGMThinPlateSplineKernel&) = delete;
  void operator=(const vtkMGMThinPlateSplineKernel&) = delete;
};

#endif
