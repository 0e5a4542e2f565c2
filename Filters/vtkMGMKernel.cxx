// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMKernel.h"

#include "MGMInterpolation.h"

static_assert(vtkMGMKernel::CUSTOM == static_cast<int>(mgm::KernelType::Custom),
  "CUSTOM is the core's custom kernel");

double vtkMGMKernel::EvaluateFunction(double r) const
{
  const int function = this->GetFunction();
  if (function == CUSTOM)
  {
    return 0.0; // a custom kernel overrides this
  }
  mgm::Kernel kernel;
  kernel.Type = static_cast<mgm::KernelType>(function);
  kernel.Shape = this->ShapeParameter;
  return kernel(r);
}

bool vtkMGMKernel::IsDecreasing() const
{
  const int function = this->GetFunction();
  mgm::Kernel kernel;
  kernel.Type = static_cast<mgm::KernelType>(function);
  return function != CUSTOM && kernel.Decreasing();
}

void vtkMGMKernel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShapeParameter: " << this->ShapeParameter << "\n";
}
