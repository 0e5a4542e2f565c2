// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMKernel.h"

#include "MGMInterpolation.h"

double vtkMGMKernel::Evaluate(double r) const
{
  const mgm::Kernel kernel{ static_cast<mgm::KernelType>(this->GetFunction()),
    this->ShapeParameter };
  return kernel(r);
}

void vtkMGMKernel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShapeParameter: " << this->ShapeParameter << "\n";
}
