// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkWendlandKernel.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkWendlandKernel);

double vtkWendlandKernel::EvaluateFunction(double r) const
{
  const double q = this->ShapeParameter * r;
  return q < 1.0 ? std::pow(1.0 - q, 4) * (4.0 * q + 1.0) : 0.0;
}
