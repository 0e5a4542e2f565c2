// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMRootFinder.h"

#include "MGMGeometricFlood.h" // NearestPointsByScan
#include "MGMGeometry.h"
#include "vtkMGMFlood.h" // the root modes

#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <limits>

namespace mgm
{
namespace vtk
{
RootFinder::RootFinder(vtkUnstructuredGrid* mesh,
  const MeshTopology& topology,
  const std::vector<double>& nodes,
  int nodeDimension)
  : Mesh(mesh)
  , Topology(topology)
  , Nodes(nodes)
  , NodeDimension(nodeDimension)
{
}

std::vector<std::vector<FloodRoot>> RootFinder::Find(const Particles& particles,
  int mode,
  int numberOfRoots,
  bool hybrid,
  std::vector<std::int64_t>& outside,
  std::vector<double>* enclosingKeys)
{
  const vtkIdType n = static_cast<vtkIdType>(this->Nodes.size() / 3);
  if (enclosingKeys)
  {
    enclosingKeys->assign(3 * particles.Size(), std::numeric_limits<double>::infinity());
  }
  if (mode == vtkMGMFlood::ENCLOSING_CELL && this->VolumeOfCell.empty())
  {
    this->Enclosing.reset(new EnclosingVolume(this->Mesh));
    this->VolumeOfCell.assign(this->Mesh->GetNumberOfCells(), -1);
    for (std::size_t v = 0; v < this->Topology.CellIds.size(); ++v)
    {
      this->VolumeOfCell[this->Topology.CellIds[v]] = static_cast<std::int64_t>(v);
    }
  }
  // the first search of a mesh for a few particles scans the nodes (cheaper than building
  // the locator); the locator is built for the next searches, or for many particles
  this->Scan = this->Searches++ == 0 && particles.Size() <= 64;
  if (!this->Scan && !this->NodeLocator)
  {
    this->NodeLocator = PointLocator(this->Nodes);
  }
  vtkNew<vtkIdList> found;
  std::vector<std::vector<FloodRoot>> roots(particles.Size());
  for (std::size_t p = 0; p < particles.Size(); ++p)
  {
    double x[3] = {
      particles.Points[3 * p], particles.Points[3 * p + 1], particles.Points[3 * p + 2]
    };
    found->Reset();
    if (mode == vtkMGMFlood::ENCLOSING_CELL)
    {
      double key[3];
      const vtkIdType cell = this->Enclosing->Find(x, key);
      const std::int64_t volume = cell >= 0 ? this->VolumeOfCell[cell] : -1;
      if (enclosingKeys)
      {
        std::copy(key, key + 3, enclosingKeys->begin() + 3 * p);
      }
      if (volume < 0)
      {
        outside.push_back(static_cast<std::int64_t>(p));
      }
      else if (this->NodeDimension == 3)
      {
        found->InsertNextId(volume);
      }
      else
      {
        for (std::int64_t id : this->Topology.Cells.CellPoints(volume))
        {
          found->InsertNextId(id);
        }
      }
    }
    if (found->GetNumberOfIds() == 0)
    {
      const int k = mode == vtkMGMFlood::NEAREST_VERTICES ? numberOfRoots : 1;
      this->NearestNodes(x, std::min<vtkIdType>(k, n), found);
    }
    for (vtkIdType i = 0; i < found->GetNumberOfIds(); ++i)
    {
      const std::int64_t node = found->GetId(i);
      const double* y = &this->Nodes[3 * node];
      const double d = Distance(x, y);
      roots[p].push_back({ node, hybrid ? d : 0.0 });
    }
  }
  return roots;
}

void RootFinder::NearestNodes(const double x[3], vtkIdType k, vtkIdList* nearest)
{
  nearest->Reset();
  if (k <= 0)
  {
    return;
  }
  if (this->Scan)
  {
    for (std::int64_t node : NearestPointsByScan(
           this->Nodes.data(), this->Nodes.size() / 3, x, static_cast<std::size_t>(k)))
    {
      nearest->InsertNextId(node);
    }
    return;
  }
  this->NodeLocator->FindClosestNPoints(k, x, this->Candidates);
  const double* last =
    &this->Nodes[3 * this->Candidates->GetId(this->Candidates->GetNumberOfIds() - 1)];
  const double radius = Distance(x, last);
  this->NodeLocator->FindPointsWithinRadius(radius * (1.0 + 1e-12) + 1e-300, x, this->Candidates);
  std::vector<std::pair<double, vtkIdType>> ranked;
  for (vtkIdType i = 0; i < this->Candidates->GetNumberOfIds(); ++i)
  {
    const vtkIdType node = this->Candidates->GetId(i);
    ranked.emplace_back(Distance(x, &this->Nodes[3 * node]), node);
  }
  std::sort(ranked.begin(),
    ranked.end(),
    [&](const auto& a, const auto& b)
    {
      if (a.first != b.first)
      {
        return a.first < b.first;
      }
      const double* pa = &this->Nodes[3 * a.second];
      const double* pb = &this->Nodes[3 * b.second];
      return std::lexicographical_compare(pa, pa + 3, pb, pb + 3);
    });
  for (vtkIdType i = 0; i < k && i < static_cast<vtkIdType>(ranked.size()); ++i)
  {
    nearest->InsertNextId(ranked[i].second);
  }
}

} // namespace vtk
} // namespace mgm
