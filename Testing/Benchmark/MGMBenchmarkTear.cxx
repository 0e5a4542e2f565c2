// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the topological mapping (paper 4.3): the cost of one tearing event with its
// local re-flood and the remapping of the points it changed, on tetrahedral boxes of 10k,
// 100k and 1M cells with particles a fixed distance apart (so the affected region has the
// same size), then at 100k cells with particles 2, 4 and 8 cubes apart (the region grows).
// The peer: what recomputing the geometrical mapping of the whole mesh would cost (graph
// build and topological flood, K = 1), the same run.
// Usage: MGMBenchmarkTear [--quick]   (medians of 5 events; --quick: small meshes only)
#include "MGMBenchmarkMeshes.h"
#include "MGMMotionMap.h"
#include "MGMTear.h"
#include "MGMTopologicalFlood.h"

#include <cstdio>
#include <cstring>

using namespace mgm;
using namespace mgm::benchmark;

namespace
{
struct Lattice
{
  int Spacing, Count[3];
  std::vector<double> Particles;
  std::vector<std::int64_t> Ids; // the lattice cell of each point: one particle each

  Lattice(const TetrahedralBox& box, int spacing)
    : Spacing(spacing)
  {
    for (int a = 0; a < 3; ++a)
      Count[a] = std::max(1, box.N[a] / spacing);
    for (int k = 0; k < Count[2]; ++k)
      for (int j = 0; j < Count[1]; ++j)
        for (int i = 0; i < Count[0]; ++i)
          Particles.insert(Particles.end(),
            { spacing * (i + 0.5) + 0.13, spacing * (j + 0.5) + 0.07, spacing * (k + 0.5) + 0.05 });
    const std::size_t n = box.Points.size() / 3;
    for (std::size_t v = 0; v < n; ++v)
    {
      int c[3];
      for (int a = 0; a < 3; ++a)
        c[a] = std::min(Count[a] - 1, static_cast<int>(box.Points[3 * v + a] / spacing));
      Ids.push_back(Index(c[0], c[1], c[2]));
    }
  }
  std::int64_t Index(int i, int j, int k) const { return i + Count[0] * (j + Count[1] * k); }
};

struct EventCost
{
  double Milliseconds = 0, Region = 0, Cells = 0, Changed = 0;
};

/// The median over 5 events between neighbours along x in the middle of the box.
EventCost OneEvent(const TetrahedralBox& box, const Lattice& lattice, double& setupSeconds)
{
  const auto start = std::chrono::steady_clock::now();
  TearingMesh mesh(
    box.Cells, box.Points.data(), lattice.Ids.data(), nullptr, 1, lattice.Particles.size() / 3);
  setupSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<double> times, regions, cells, changed;
  const int i = lattice.Count[0] / 2 - 1, m[3] = { 0, 1, -1 };
  for (int e = 0; e < 5; ++e)
  {
    const int j = std::min(lattice.Count[1] - 1, std::max(0, lattice.Count[1] / 2 + m[e % 3]));
    const int k =
      std::min(lattice.Count[2] - 1, std::max(0, lattice.Count[2] / 2 + (e / 3) * 2 - 1));
    const std::int64_t a = lattice.Index(i, j, k), b = lattice.Index(i + 1, j, k);
    std::size_t region = 0;
    for (std::int64_t id : lattice.Ids)
      region += id == a || id == b;
    const auto t0 = std::chrono::steady_clock::now();
    const TearResult r = mesh.Tear(a, b, lattice.Particles.data());
    // the changed points' motion, rebuilt for them only (what vtkMGMTear does)
    const std::size_t n = r.ChangedPoints.size();
    std::vector<double> nodes(3 * n);
    std::vector<std::int64_t> ids(n);
    for (std::size_t q = 0; q < n; ++q)
    {
      std::copy_n(&mesh.Rest[3 * r.ChangedPoints[q]], 3, &nodes[3 * q]);
      ids[q] = mesh.Ids[r.ChangedPoints[q]];
    }
    MotionFunction function;
    MotionParameters parameters;
    parameters.Method = MotionMethod::WeightedMean;
    function.Build(parameters,
      Association{ ids.data(), n, 1 },
      nodes.data(),
      lattice.Particles.data(),
      lattice.Particles.size() / 3,
      nullptr);
    times.push_back(
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    regions.push_back(static_cast<double>(region));
    cells.push_back(static_cast<double>(r.SourceCells.size()));
    changed.push_back(static_cast<double>(n));
    if (r.Duplicated == 0)
      std::printf("  (event %d tore nothing: frontier %s)\n", e, FrontierName(r.Type));
  }
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  return { median(times), median(regions), median(cells), median(changed) };
}

/// The global alternative: rebuild the graph and flood the whole mesh from every particle.
double GlobalReflood(const TetrahedralBox& box, const Lattice& lattice)
{
  return MedianSeconds(3,
    [&]
    {
      const Graph graph = BuildCellGraph(box.Cells, 0, 1);
      std::vector<std::vector<FloodRoot>> roots(lattice.Particles.size() / 3);
      for (std::size_t p = 0; p < roots.size(); ++p)
        roots[p].push_back({ box.NearestVertex(&lattice.Particles[3 * p]), 0.0 });
      std::vector<std::int64_t> ids(graph.NumberOfNodes());
      std::vector<double> weights(graph.NumberOfNodes());
      FloodParameters parameters;
      parameters.MaximumNumberOfParticles = 1;
      TopologicalFlood(graph, {}, roots, parameters, ids.data(), weights.data());
    });
}
} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("One tearing event (split, unsew, local re-flood, remap of the changed points),\n"
              "median of 5 events; particles 4 cubes apart: the same affected region.\n");
  std::printf("%10s %8s %10s %9s %8s %9s %11s %12s %8s\n",
    "cells",
    "spacing",
    "event ms",
    "region",
    "cells",
    "changed",
    "setup ms",
    "global ms",
    "ratio");
  auto row = [&](int n, int spacing)
  {
    const TetrahedralBox box(n, n, n);
    const Lattice lattice(box, spacing);
    double setup = 0;
    const EventCost cost = OneEvent(box, lattice, setup);
    const double global = 1e3 * GlobalReflood(box, lattice);
    std::printf("%10zu %8d %10.3f %9.0f %8.0f %9.0f %11.1f %12.1f %7.0fx\n",
      box.Cells.NumberOfCells(),
      spacing,
      cost.Milliseconds,
      cost.Region,
      cost.Cells,
      cost.Changed,
      1e3 * setup,
      global,
      global / cost.Milliseconds);
    std::fflush(stdout);
  };
  for (int n : quick ? std::vector<int>{ 12 } : std::vector<int>{ 12, 26, 55 })
    row(n, 4);
  std::printf("\n100k cells, particles 2, 4 and 8 cubes apart: the cost follows the region.\n");
  for (int spacing : { 2, 4, 8 })
    row(quick ? 12 : 26, spacing);
  std::printf("peak memory %.0f MiB\n", PeakMemoryMiB());
  return 0;
}
