// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMThinPlateSplineKernel.h"

#include "MGMInterpolation.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMGMThinPlateSplineKernel);

int vtkMGMThinPlateSplineKernel::GetFunction() const
{
  return static_cast<int>(mgm::KernelType::ThinPlateSpline);
}
