// SPDX-License-Identifier: GPL-3.0-or-later
// Seeded random inputs for the core tests; every test prints the seed it used.
#ifndef MGMTestUtilities_h
#define MGMTestUtilities_h

#include "MGMCellGraph.h"

#include <cstdint>
#include <iostream>
#include <random>
#include <vector>

namespace mgm
{
namespace test
{
inline std::uint32_t Seed(std::uint32_t seed)
{
  std::cout << "[ seed     ] " << seed << std::endl;
  return seed;
}

inline std::vector<double> RandomPoints(std::size_t n,
  std::mt19937& rng,
  double low = -1.0,
  double high = 1.0)
{
  std::uniform_real_distribution<double> u(low, high);
  std::vector<double> points(3 * n);
  for (double& c : points)
  {
    c = u(rng);
  }
  return points;
}
/// A box of nx*ny*nz cubes, each as one hexahedron (6 quad faces) or 6 tetrahedra.
inline mgm::VolumeCells Box(int nx, int ny, int nz, bool tetrahedra)
{
  mgm::VolumeCells cells;
  cells.NumberOfPoints = static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1));
  auto id = [&](int i, int j, int k)
  { return static_cast<std::int64_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  auto addFace = [&](std::initializer_list<std::int64_t> f)
  {
    for (const std::int64_t point : f) // (one by one: GCC 12 warns falsely on insert here)
    {
      cells.FacePoints.push_back(point);
    }
    cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        const std::int64_t v[8] = { id(i, j, k),
          id(i + 1, j, k),
          id(i + 1, j + 1, k),
          id(i, j + 1, k),
          id(i, j, k + 1),
          id(i + 1, j, k + 1),
          id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) };
        if (!tetrahedra)
        {
          addFace({ v[0], v[3], v[2], v[1] });
          addFace({ v[4], v[5], v[6], v[7] });
          addFace({ v[0], v[1], v[5], v[4] });
          addFace({ v[1], v[2], v[6], v[5] });
          addFace({ v[2], v[3], v[7], v[6] });
          addFace({ v[3], v[0], v[4], v[7] });
          cells.CellFaceOffsets.push_back(static_cast<std::int64_t>(cells.FaceOffsets.size() - 1));
          continue;
        }
        // six tetrahedra around the diagonal v0-v6 (a conforming split of the grid)
        const int ring[6] = { 1, 2, 3, 7, 4, 5 };
        for (int t = 0; t < 6; ++t)
        {
          const std::int64_t a = v[0], b = v[6], c = v[ring[t]], d = v[ring[(t + 1) % 6]];
          addFace({ a, c, d });
          addFace({ b, d, c });
          addFace({ a, b, c });
          addFace({ a, d, b });
          cells.CellFaceOffsets.push_back(static_cast<std::int64_t>(cells.FaceOffsets.size() - 1));
        }
      }
  return cells;
}

} // namespace test
} // namespace mgm

#endif
