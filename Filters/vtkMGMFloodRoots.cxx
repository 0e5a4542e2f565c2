// SPDX-License-Identifier: GPL-3.0-or-later
// vtkMGMFlood's inputs to the topological and hybrid floods (paper 4.1.1): the hybrid
// metric's arc and node weights, and each particle's roots.
#include "vtkMGMFloodState.h"

#include "vtkMultiProcessController.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <string>

std::string vtkMGMFlood::ReadCosts(vtkUnstructuredGrid* mesh, Run& run) const
{
  std::string problem;
  if (this->Metric == HYBRID && run.NumberOfNodes > 0) // (an empty piece may lack the arrays)
  {
    std::vector<double> values;
    if (this->ArcWeightArrayName && *this->ArcWeightArrayName)
    {
      problem = mgm::vtk::ReadNodeArray(
        mesh, this->ArcWeightArrayName, this->NodeDimension, *run.Topology, values);
      run.Costs.Arcs = problem.empty() ? mgm::ArcMeans(*run.Graph, values.data()) : run.Costs.Arcs;
      run.ArcValues = std::move(values);
    }
    else
    {
      run.Costs.Arcs = mgm::ArcLengths(*run.Graph, run.Nodes->data());
    }
    if (problem.empty() && this->NodeWeightArrayName && *this->NodeWeightArrayName)
    {
      problem = mgm::vtk::ReadNodeArray(
        mesh, this->NodeWeightArrayName, this->NodeDimension, *run.Topology, run.Costs.Nodes);
    }
  }
  return problem;
}

void vtkMGMFlood::FindRoots(vtkUnstructuredGrid* mesh, Run& run, vtkMultiProcessController* pieces)
{
  MeshCache& cache = *this->Meshes;
  std::vector<std::int64_t> outside;
  std::unique_ptr<mgm::vtk::RootFinder>& finder = cache.Roots[run.VertexNodes ? 0 : 1];
  if (!finder && run.NumberOfNodes > 0)
  {
    finder.reset(new mgm::vtk::RootFinder(mesh, *run.Topology, *run.Nodes, this->NodeDimension));
  }
  std::vector<double> enclosingKeys(
    3 * run.Particles.Size(), std::numeric_limits<double>::infinity());
  if (finder)
  {
    run.Roots = finder->Find(run.Particles,
      this->RootMode,
      this->NumberOfRoots,
      this->Metric == HYBRID,
      outside,
      &enclosingKeys);
  }
  else // an empty piece: no roots here, every particle outside it
  {
    run.Roots.assign(run.Particles.Size(), {});
    for (std::size_t p = 0; p < run.Particles.Size(); ++p)
    {
      outside.push_back(static_cast<std::int64_t>(p));
    }
  }
  if (pieces)
  {
    mgm::vtk::GlobalRoots(pieces,
      run.VertexNodes ? cache.Piece.GlobalIds : cache.Piece.VolumeGlobalIds,
      run.VertexNodes ? cache.Piece.Local : cache.Piece.LocalVolume,
      *run.Nodes,
      run.Particles.Points,
      this->RootMode == ENCLOSING_CELL,
      this->RootMode == NEAREST_VERTICES ? this->NumberOfRoots : 1,
      this->Metric == HYBRID,
      enclosingKeys,
      run.Roots,
      outside);
  }
  const bool speaks = !pieces || pieces->GetLocalProcessId() == 0; // one message for all pieces
  if (!outside.empty() && speaks && this->RootMode == ENCLOSING_CELL)
  {
    std::ostringstream names;
    for (std::size_t i = 0; i < std::min<std::size_t>(outside.size(), 10); ++i)
    {
      names << (i ? ", " : "") << run.Particles.Ids[outside[i]];
    }
    vtkWarningMacro("MGM Flood: " << outside.size() << " particle(s) lie in no volume of the mesh ("
                                  << names.str() << (outside.size() > 10 ? ", ..." : "")
                                  << "); their root is their nearest node.");
  }
}
