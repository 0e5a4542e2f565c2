// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMInverseQuadraticKernel.h"

#include "MGMInterpolation.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMGMInverseQuadraticKernel);

int vtkMGMInverseQuadraticKernel::GetFunction() const
{
  return static_cast<int>(mgm::KernelType::InverseQuadratic);
}
