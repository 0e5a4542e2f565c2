// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMMultiquadricKernel.h"

#include "MGMInterpolation.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMGMMultiquadricKernel);

int vtkMGMMultiquadricKernel::GetFunction() const
{
  return static_cast<int>(mgm::KernelType::Multiquadric);
}
