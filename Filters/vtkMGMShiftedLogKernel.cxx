// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMShiftedLogKernel.h"

#include "MGMInterpolation.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMGMShiftedLogKernel);

int vtkMGMShiftedLogKernel::GetFunction() const
{
  return static_cast<int>(mgm::KernelType::ShiftedLog);
}
