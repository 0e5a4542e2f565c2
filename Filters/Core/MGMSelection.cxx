// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMSelection.h"

#include "MGMError.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace mgm
{
void SelectBest(const std::int64_t* floodIds,
  const double* floodWeights,
  std::size_t numberOfNodes,
  int floodWidth,
  const double* coefficients,
  std::size_t numberOfParticles,
  int count,
  std::int64_t* ids,
  double* weights)
{
  if (count < 1)
  {
    throw Error("Count is " + std::to_string(count) +
                ": each node must keep at least one particle; set it to 1 or more.");
  }
  if (coefficients)
  {
    for (std::size_t j = 0; j < numberOfParticles; ++j)
    {
      if (!(coefficients[j] > 0.0) || !std::isfinite(coefficients[j]))
      {
        throw Error("particle " + std::to_string(j) + " has influence coefficient " +
                    std::to_string(coefficients[j]) +
                    ": coefficients multiply the weights and must be finite and > 0.");
      }
    }
  }
  const std::int64_t n = static_cast<std::int64_t>(numberOfNodes);
#pragma omp parallel for schedule(static)
  for (std::int64_t node = 0; node < n; ++node)
  {
    std::vector<std::pair<double, std::int64_t>> candidates;
    candidates.reserve(floodWidth);
    for (int k = 0; k < floodWidth; ++k)
    {
      const std::int64_t j = floodIds[node * floodWidth + k];
      if (j < 0)
      {
        continue;
      }
      const double c = coefficients ? coefficients[j] : 1.0;
      candidates.emplace_back(floodWeights[node * floodWidth + k] * c, j);
    }
    const std::size_t kept = std::min<std::size_t>(candidates.size(), count);
    std::partial_sort(candidates.begin(), candidates.begin() + kept, candidates.end());
    for (int k = 0; k < count; ++k)
    {
      const bool present = static_cast<std::size_t>(k) < kept;
      ids[node * count + k] = present ? candidates[k].second : -1;
      weights[node * count + k] = present ? candidates[k].first : -1.0;
    }
  }
}

std::int64_t LabelClusters(const std::int64_t* ids,
  std::size_t numberOfNodes,
  int width,
  std::int64_t* clusters)
{
  std::map<std::vector<std::int64_t>, std::int64_t> labels;
  std::vector<std::int64_t> key;
  for (std::size_t node = 0; node < numberOfNodes; ++node)
  {
    key.assign(ids + node * width, ids + (node + 1) * width);
    key.erase(std::remove(key.begin(), key.end(), -1), key.end());
    std::sort(key.begin(), key.end());
    auto inserted = labels.emplace(key, static_cast<std::int64_t>(labels.size()));
    clusters[node] = inserted.first->second;
  }
  return static_cast<std::int64_t>(labels.size());
}
} // namespace mgm
