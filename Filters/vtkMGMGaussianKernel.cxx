// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMGaussianKernel.h"

#include "MGMInterpolation.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMGMGaussianKernel);

int vtkMGMGaussianKernel::GetFunction() const
{
  return static_cast<int>(mgm::KernelType::Gaussian);
}
