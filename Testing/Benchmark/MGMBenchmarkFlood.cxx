// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the geometrical mapping's weighting (paper 4.1.1, section 5's figures):
//   - 100k tetrahedra, 8 particles (the paper: 0.2 s geometric, 3.5 s topological, one
//     2012 core): geometric flood, topological full flood (K = 8), graph build apart,
//     and the same floods by scipy.sparse.csgraph.dijkstra on the same graph;
//   - 1M tetrahedra, 1000 particles, K = 8: geometric and topological, peak memory.
// Usage: MGMBenchmarkFlood [--quick]   (medians of 5 runs; --quick: 1 run, small meshes)
#include "MGMBenchmarkMeshes.h"
#include "MGMGeometricFlood.h"
#include "MGMTopologicalFlood.h"

#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <unistd.h>

#ifndef MGM_SCIPY_SCRIPT
#define MGM_SCIPY_SCRIPT "scipy_flood.py"
#endif

using namespace mgm;
using namespace mgm::benchmark;

namespace
{
struct FloodResult
{
  std::vector<std::int64_t> Ids;
  std::vector<double> Weights;
};

FloodResult Topological(const Graph& graph,
  const TetrahedralBox& box,
  const std::vector<double>& particles,
  int K)
{
  std::vector<std::vector<FloodRoot>> roots(particles.size() / 3);
  for (std::size_t p = 0; p < roots.size(); ++p)
    roots[p].push_back({ box.NearestVertex(&particles[3 * p]), 0.0 });
  FloodResult r{ std::vector<std::int64_t>(graph.NumberOfNodes() * K),
    std::vector<double>(graph.NumberOfNodes() * K) };
  FloodParameters parameters;
  parameters.MaximumNumberOfParticles = K;
  TopologicalFlood(graph, {}, roots, parameters, r.Ids.data(), r.Weights.data());
  return r;
}

FloodResult Geometric(const TetrahedralBox& box, const std::vector<double>& particles, int K)
{
  const std::size_t n = box.Points.size() / 3;
  FloodResult r{ std::vector<std::int64_t>(n * K), std::vector<double>(n * K) };
  FloodParameters parameters;
  parameters.MaximumNumberOfParticles = K;
  GeometricFlood(box.Points.data(),
    n,
    particles.data(),
    particles.size() / 3,
    parameters,
    r.Ids.data(),
    r.Weights.data());
  return r;
}

template<typename T>
void Dump(const std::string& path, const std::vector<T>& values)
{
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(values.data()),
    static_cast<std::streamsize>(values.size() * sizeof(T)));
}

/// Runs scipy on the dumped graph; returns its median seconds, -1 when it could not run.
double Scipy(const Graph& graph,
  const std::vector<std::int64_t>& roots,
  const FloodResult& ours,
  int K,
  int repeats)
{
  const std::string dir = "/tmp/mgm-benchmark-flood-" + std::to_string(::getpid());
  std::system(("mkdir -p " + dir).c_str());
  Dump(dir + "/offsets.i64", graph.Offsets);
  Dump(dir + "/targets.i64", graph.Targets);
  Dump(dir + "/roots.i64", roots);
  Dump(dir + "/ours.f64", ours.Weights);
  const std::string command = "/usr/bin/python3 " MGM_SCIPY_SCRIPT " " + dir + " " +
                              std::to_string(K) + " " + std::to_string(repeats);
  FILE* pipe = ::popen(command.c_str(), "r");
  double seconds = -1.0, difference = -1.0;
  if (pipe)
  {
    char line[512];
    while (std::fgets(line, sizeof line, pipe))
    {
      std::sscanf(line, "scipy median %lf s, max difference %lf", &seconds, &difference);
      std::cout << "  | " << line;
    }
    ::pclose(pipe);
  }
  std::system(("rm -rf " + dir).c_str());
  return seconds;
}
} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int repeats = quick ? 1 : 5;
  std::cout << "MGMBenchmarkFlood: " << std::thread::hardware_concurrency() << " cores, "
            << omp_get_max_threads() << " OpenMP threads; medians of " << repeats << " runs\n";

  // The paper's case: ~100k tetrahedra, 8 particles.
  {
    const TetrahedralBox box = quick ? TetrahedralBox(10, 10, 10) : TetrahedralBox(26, 26, 25);
    const auto particles = box.RandomParticles(8, 2012);
    Graph graph;
    const double build = MedianSeconds(repeats, [&] { graph = BuildCellGraph(box.Cells, 0, 1); });
    FloodResult geometric, topological;
    const double tGeometric =
      MedianSeconds(repeats, [&] { geometric = Geometric(box, particles, 8); });
    const double tTopological =
      MedianSeconds(repeats, [&] { topological = Topological(graph, box, particles, 8); });
    std::printf("%zu tetrahedra, %zu vertices, %zu arcs, 8 particles, K = 8\n",
      box.Cells.NumberOfCells(),
      graph.NumberOfNodes(),
      graph.NumberOfArcs());
    std::printf(
      "  geometric flood            %8.2f ms   (target <= 5 ms; paper 200 ms)\n", 1e3 * tGeometric);
    std::printf("  graph build (adjacency)    %8.2f ms\n", 1e3 * build);
    std::printf("  topological full flood     %8.2f ms   (target <= 50 ms; paper 3500 ms with the "
                "adjacency)\n",
      1e3 * tTopological);
    std::printf("  topological incl. build    %8.2f ms   (paper / ours = %.0f x)\n",
      1e3 * (build + tTopological),
      3.5 / (build + tTopological));
    std::vector<std::int64_t> roots;
    for (std::size_t p = 0; p < 8; ++p)
      roots.push_back(box.NearestVertex(&particles[3 * p]));
    const double scipy = Scipy(graph, roots, topological, 8, repeats);
    if (scipy > 0)
      std::printf("  scipy.sparse.csgraph.dijkstra / ours = %.2f (same graph, same 8 floods)\n",
        scipy / tTopological);
    else
      std::printf("  scipy comparison did not run (install python3-scipy)\n");
  }

  // The scale case: ~1M tetrahedra, 1000 particles, K = 8.
  {
    const TetrahedralBox box = quick ? TetrahedralBox(20, 20, 20) : TetrahedralBox(56, 56, 53);
    const auto particles = box.RandomParticles(1000, 7);
    const double before = PeakMemoryMiB();
    Graph graph;
    const double build = MedianSeconds(repeats, [&] { graph = BuildCellGraph(box.Cells, 0, 1); });
    FloodResult geometric, topological;
    const double tGeometric =
      MedianSeconds(repeats, [&] { geometric = Geometric(box, particles, 8); });
    const double tTopological =
      MedianSeconds(repeats, [&] { topological = Topological(graph, box, particles, 8); });
    const double bytesPerNode = 8.0 * (sizeof(std::int64_t) + sizeof(double));
    std::printf("%zu tetrahedra, %zu vertices, 1000 particles, K = 8\n",
      box.Cells.NumberOfCells(),
      graph.NumberOfNodes());
    std::printf("  geometric flood            %8.1f ms   (target <= 2000 ms)\n", 1e3 * tGeometric);
    std::printf("  graph build (adjacency)    %8.1f ms\n", 1e3 * build);
    std::printf(
      "  topological flood          %8.1f ms   (target <= 2000 ms)\n", 1e3 * tTopological);
    std::printf(
      "  output K x nodes           %8.1f MiB; peak memory %.1f MiB (%.1f MiB before this case)\n",
      bytesPerNode * graph.NumberOfNodes() / 1048576.0,
      PeakMemoryMiB(),
      before);
  }
  return 0;
}
