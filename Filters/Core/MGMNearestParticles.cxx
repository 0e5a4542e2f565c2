// SPDX-License-Identifier: GPL-3.0-or-later
// The nearest particle of each node by scaled distance (MGMFilter.h): a grid of the
// particles searched ring by ring when the scale is the same for all, else a scan.
#include "MGMFilter.h"

#include "MGMError.h"
#include "MGMGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mgm
{
namespace
{
/// The particles binned in a uniform grid of about one particle per cell (CSR).
struct ParticleGrid
{
  std::array<double, 3> Origin{}, Size{};
  std::array<std::int64_t, 3> Cells{ 1, 1, 1 };
  std::vector<std::int64_t> Offsets, Members;

  ParticleGrid(const double* particles, std::size_t n)
  {
    std::array<double, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::numeric_limits<double>::infinity();
      hi[k] = -lo[k];
    }
    for (std::size_t p = 0; p < n; ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], particles[3 * p + k]);
        hi[k] = std::max(hi[k], particles[3 * p + k]);
      }
    }
    double extent = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      extent = std::max(extent, hi[k] - lo[k]);
    }
    const double side =
      extent > 0.0 ? extent / std::max(1.0, std::cbrt(static_cast<double>(n))) : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      this->Origin[k] = lo[k];
      this->Cells[k] = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::ceil((hi[k] - lo[k]) / side)), 1, 256);
      this->Size[k] = std::max((hi[k] - lo[k]) / static_cast<double>(this->Cells[k]), 1e-300);
    }
    const std::int64_t total = this->Cells[0] * this->Cells[1] * this->Cells[2];
    this->Offsets.assign(static_cast<std::size_t>(total + 1), 0);
    std::vector<std::int64_t> cellOf(n);
    for (std::size_t p = 0; p < n; ++p)
    {
      cellOf[p] = this->Index(this->CellOf(particles + 3 * p));
      ++this->Offsets[cellOf[p] + 1];
    }
    for (std::int64_t c = 0; c < total; ++c)
    {
      this->Offsets[c + 1] += this->Offsets[c];
    }
    this->Members.resize(n);
    std::vector<std::int64_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (std::size_t p = 0; p < n; ++p) // (ascending within a cell)
    {
      this->Members[fill[cellOf[p]]++] = static_cast<std::int64_t>(p);
    }
  }
  std::array<std::int64_t, 3> CellOf(const double* x) const
  {
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
    {
      c[k] = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((x[k] - this->Origin[k]) / this->Size[k])),
        0,
        this->Cells[k] - 1);
    }
    return c;
  }
  std::int64_t Index(const std::array<std::int64_t, 3>& c) const
  {
    return (c[2] * this->Cells[1] + c[1]) * this->Cells[0] + c[0];
  }
};
} // namespace

void NearestScaledParticles(const double* nodes,
  std::size_t numberOfNodes,
  const double* particles,
  std::size_t numberOfParticles,
  const double* coefficients,
  std::int64_t* ids,
  double* distances)
{
  const auto n = static_cast<std::int64_t>(numberOfNodes);
  bool uniform = true;
  for (std::size_t p = 1; coefficients && p < numberOfParticles; ++p)
  {
    uniform = uniform && coefficients[p] == coefficients[0];
  }
  if (numberOfParticles == 0 || !uniform)
  {
    // by scaled distance: every particle
#pragma omp parallel for schedule(                                                                 \
  static) if (n * static_cast <std::int64_t>(numberOfParticles) > ParallelThreshold)
    for (std::int64_t node = 0; node < n; ++node)
    {
      ids[node] = -1;
      distances[node] = std::numeric_limits<double>::infinity();
      for (std::size_t p = 0; p < numberOfParticles; ++p)
      {
        const double d = Distance(nodes + 3 * node, particles + 3 * p) * coefficients[p];
        if (d < distances[node])
        {
          distances[node] = d;
          ids[node] = static_cast<std::int64_t>(p);
        }
      }
    }
    return;
  }
  const ParticleGrid grid(particles, numberOfParticles);
  const double scale = coefficients ? coefficients[0] : 1.0;
#pragma omp parallel for schedule(static) if (n > ParallelThreshold)
  for (std::int64_t node = 0; node < n; ++node)
  {
    const double* x = nodes + 3 * node;
    const std::array<std::int64_t, 3> home = grid.CellOf(x);
    double best = std::numeric_limits<double>::infinity();
    std::int64_t chosen = -1;
    for (std::int64_t r = 0;; ++r)
    {
      // the shell of cells at Chebyshev distance r from home (its cells alone, each once)
      bool covered = true;
      std::array<std::int64_t, 3> lo{}, hi{};
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::max<std::int64_t>(0, home[k] - r);
        hi[k] = std::min<std::int64_t>(grid.Cells[k] - 1, home[k] + r);
        covered = covered && lo[k] == 0 && hi[k] == grid.Cells[k] - 1;
      }
      for (std::int64_t c2 = lo[2]; c2 <= hi[2]; ++c2)
      {
        for (std::int64_t c1 = lo[1]; c1 <= hi[1]; ++c1)
        {
          // on the shell: every cell of the row when (c1, c2) is, else its two ends
          const bool face = std::max(std::abs(c1 - home[1]), std::abs(c2 - home[2])) == r;
          for (std::int64_t c0 = face ? lo[0] : home[0] - r; c0 <= (face ? hi[0] : home[0] + r);
               c0 += face ? 1 : 2 * r)
          {
            if (c0 < lo[0] || c0 > hi[0])
            {
              continue;
            }
            const std::int64_t cell = grid.Index({ c0, c1, c2 });
            for (std::int64_t m = grid.Offsets[cell]; m < grid.Offsets[cell + 1]; ++m)
            {
              const std::int64_t p = grid.Members[m];
              const double d = Distance(x, particles + 3 * p);
              if (d < best || (d == best && p < chosen))
              {
                best = d;
                chosen = p;
              }
            }
          }
        }
      }
      if (covered)
      {
        break;
      }
      // a particle beyond this box is at least this far from x (0 when x is outside it)
      double bound = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
      {
        const double from = grid.Origin[k] + static_cast<double>(home[k] - r) * grid.Size[k];
        const double to = grid.Origin[k] + static_cast<double>(home[k] + r + 1) * grid.Size[k];
        bound = std::min(bound, std::max(0.0, std::min(x[k] - from, to - x[k])));
      }
      if (best < bound)
      {
        break;
      }
    }
    ids[node] = chosen;
    distances[node] = best * scale;
  }
}
} // namespace mgm
