// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMInverseMultiquadricKernel.h"

#include "MGMInterpolation.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMGMInverseMultiquadricKernel);

int vtkMGMInverseMultiquadricKernel::GetFunction() const
{
  return static_cast<int>(mgm::KernelType::InverseMultiquadric);
}
