// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMTearInput.h"

#include "MGMError.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

#include <algorithm>

namespace mgm
{
namespace vtk
{
std::string TearInput::Extract(vtkPointSet* particles, const Particles& rest, bool brokenLinkEvents)
{
  const std::string problem = ExtractFrame(particles, rest, this->Frame);
  vtkAbstractArray* linkArray = particles->GetFieldData()->GetAbstractArray(BrokenLinksName);
  auto* links = vtkDataArray::SafeDownCast(linkArray);
  if (!problem.empty() || !brokenLinkEvents || !linkArray)
  {
    return problem;
  }
  if (!links || links->GetNumberOfComponents() != 3)
  {
    return std::string("the particles' field array ") + BrokenLinksName + " has " +
           std::to_string(linkArray->GetNumberOfComponents()) + " components of type " +
           linkArray->GetDataTypeAsString() +
           "; it needs 3 numbers per link (particle A, particle B, time), or turn "
           "BrokenLinkEvents off.";
  }
  this->BrokenLinks.resize(3 * static_cast<std::size_t>(links->GetNumberOfTuples()));
  for (vtkIdType k = 0; k < links->GetNumberOfTuples(); ++k)
  {
    links->GetTuple(k, &this->BrokenLinks[3 * k]);
  }
  return std::string();
}

std::vector<ParticlePair> TearInput::IntactLinks(vtkPointSet* particles) const
{
  std::vector<ParticlePair> links;
  auto* poly = vtkPolyData::SafeDownCast(particles);
  if (!poly || poly->GetNumberOfLines() == 0 || !this->Frame.Matched)
  {
    return links;
  }
  vtkNew<vtkIdTypeArray> legacy;
  poly->GetLines()->ExportLegacyFormat(legacy);
  const vtkIdType* c = legacy->GetPointer(0);
  const vtkIdType* end = c + legacy->GetNumberOfValues();
  const std::vector<std::int64_t>& restIndexOf = this->Frame.RestIndexOf;
  const auto size = static_cast<vtkIdType>(restIndexOf.size());
  while (c < end)
  {
    const vtkIdType n = *c++;
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      if (c[k] < 0 || c[k + 1] < 0 || c[k] >= size || c[k + 1] >= size)
      {
        continue; // a line to a point that does not exist joins nothing
      }
      const std::int64_t a = restIndexOf[c[k]], b = restIndexOf[c[k + 1]];
      if (a >= 0 && b >= 0 && a != b)
      {
        links.push_back({ std::min(a, b), std::max(a, b), 0.0 });
      }
    }
    c += n;
  }
  return links;
}

std::vector<double> TearInput::Omega(vtkPointSet* particles,
  const std::string& name,
  std::size_t restSize) const
{
  std::vector<double> omega;
  vtkDataArray* array = particles->GetPointData()->GetArray(name.c_str());
  if (array)
  {
    const std::string problem = ReadOmega(array, name, this->Frame, restSize, omega);
    if (!problem.empty())
    {
      throw Error(problem);
    }
  }
  return omega;
}
} // namespace vtk
} // namespace mgm
