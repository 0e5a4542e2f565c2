// SPDX-License-Identifier: GPL-3.0-or-later
// Generated tetrahedral boxes and seeded particles for the benchmarks (core only, no VTK).
#ifndef MGMBenchmarkMeshes_h
#define MGMBenchmarkMeshes_h

#include "MGMTestUtilities.h" // the tetrahedral box of the tests
#include "MGMCellGraph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <sys/resource.h>
#include <vector>

namespace mgm
{
namespace benchmark
{
/// A box of n[0] x n[1] x n[2] unit cubes, each split into 6 tetrahedra around its diagonal.
struct TetrahedralBox
{
  int N[3];
  std::vector<double> Points;
  VolumeCells Cells;

  TetrahedralBox(int nx, int ny, int nz)
    : N{ nx, ny, nz }
    , Cells(mgm::test::Box(nx, ny, nz, true))
  {
    Points.reserve(3 * Cells.NumberOfPoints);
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
          Points.insert(Points.end(), { double(i), double(j), double(k) });
  }

  std::int64_t Id(int i, int j, int k) const
  {
    return i + (N[0] + 1) * (j + static_cast<std::int64_t>(N[1] + 1) * k);
  }

  /// The nearest vertex of a point inside the box (the grid's rounding).
  std::int64_t NearestVertex(const double* x) const
  {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::min(N[a], std::max(0, static_cast<int>(std::lround(x[a]))));
    return Id(c[0], c[1], c[2]);
  }

  std::vector<double> RandomParticles(std::size_t n, unsigned seed) const
  {
    std::mt19937 rng(seed);
    std::vector<double> p(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
        p[3 * i + a] = std::uniform_real_distribution<double>(0.0, N[a])(rng);
    return p;
  }
};

/// Median wall time of `repeats` runs, in seconds.
inline double MedianSeconds(int repeats, const std::function<void()>& run)
{
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    run();
    times.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

/// Peak resident memory of the process so far, in MiB.
inline double PeakMemoryMiB()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}
} // namespace benchmark
} // namespace mgm

#endif
