// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMGeometricFlood.h"

#include "MGMError.h"
#include "MGMGeometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mgm
{
void CheckFloodParameters(const FloodParameters& parameters)
{
  if (parameters.MaximumNumberOfParticles < 1)
  {
    throw Error("MaximumNumberOfParticles is " +
                std::to_string(parameters.MaximumNumberOfParticles) +
                ": each node must keep at least one particle; set it to 1 or more.");
  }
}

void GeometricFlood(const double* nodes,
  std::size_t numberOfNodes,
  const double* particles,
  std::size_t numberOfParticles,
  const FloodParameters& parameters,
  std::int64_t* ids,
  double* weights,
  const std::function<void(double)>& progress)
{
  CheckFloodParameters(parameters);
  const int K = parameters.MaximumNumberOfParticles;
  const bool hasCutoff = parameters.Cutoff >= 0.0;
  const double cutoff2 = parameters.Cutoff * parameters.Cutoff;
  const std::int64_t n = static_cast<std::int64_t>(numberOfNodes);
  // in 20 blocks of nodes when there is a progress to report (each node's result is its own)
  const std::int64_t block =
    progress ? std::max<std::int64_t>(1, (n + 19) / 20) : std::max<std::int64_t>(n, 1);
  for (std::int64_t first = 0; first < n; first += block)
  {
    const std::int64_t last = std::min(n, first + block);
#pragma omp parallel for schedule(                                                                 \
  static) if ((last - first) * static_cast <std::int64_t>(numberOfParticles) >                     \
              mgm::ParallelThreshold)
    for (std::int64_t node = first; node < last; ++node)
    {
      const double* x = nodes + 3 * node;
      std::int64_t* nodeIds = ids + node * K;
      double* nodeWeights = weights + node * K; // squared distances until the end
      int kept = 0;
      for (std::size_t j = 0; j < numberOfParticles; ++j)
      {
        const double* p = particles + 3 * j;
        const double dx = p[0] - x[0], dy = p[1] - x[1], dz = p[2] - x[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if ((hasCutoff && d2 > cutoff2) || (kept == K && d2 >= nodeWeights[K - 1]))
        {
          continue; // strict comparisons keep the lower index among equal weights
        }
        int slot = kept < K ? kept++ : K - 1;
        while (slot > 0 && nodeWeights[slot - 1] > d2)
        {
          nodeWeights[slot] = nodeWeights[slot - 1];
          nodeIds[slot] = nodeIds[slot - 1];
          --slot;
        }
        nodeWeights[slot] = d2;
        nodeIds[slot] = static_cast<std::int64_t>(j);
      }
      for (int k = 0; k < K; ++k)
      {
        if (k < kept)
        {
          nodeWeights[k] = std::sqrt(nodeWeights[k]);
        }
        else
        {
          nodeIds[k] = -1;
          nodeWeights[k] = -1.0;
        }
      }
    }
    if (progress)
    {
      progress(static_cast<double>(last) / static_cast<double>(n));
    }
  }
}

std::vector<std::int64_t> NearestPointsByScan(const double* points,
  std::size_t numberOfPoints,
  const double x[3],
  std::size_t k)
{
  // the best k so far, kept sorted (k is small: the roots of one particle)
  k = std::min(k, numberOfPoints);
  std::vector<std::pair<double, std::int64_t>> best;
  best.reserve(k + 1);
  auto before =
    [points](const std::pair<double, std::int64_t>& a, const std::pair<double, std::int64_t>& b)
  {
    if (a.first != b.first)
    {
      return a.first < b.first;
    }
    const double* pa = points + 3 * a.second;
    const double* pb = points + 3 * b.second;
    if (!std::equal(pa, pa + 3, pb))
    {
      return std::lexicographical_compare(pa, pa + 3, pb, pb + 3);
    }
    return a.second < b.second;
  };
  for (std::size_t i = 0; i < numberOfPoints && k > 0; ++i)
  {
    const std::pair<double, std::int64_t> candidate(
      Distance(x, points + 3 * i), static_cast<std::int64_t>(i));
    if (best.size() == k && !before(candidate, best.back()))
    {
      continue;
    }
    best.insert(std::upper_bound(best.begin(), best.end(), candidate, before), candidate);
    if (best.size() > k)
    {
      best.pop_back();
    }
  }
  std::vector<std::int64_t> nearest;
  for (const auto& b : best)
  {
    nearest.push_back(b.second);
  }
  return nearest;
}
} // namespace mgm
