// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMFilter.h"

#include "MGMError.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace mgm
{
namespace
{
void CheckParameters(const FilterInput& input, const FilterParameters& parameters)
{
  const FilterMode mode = parameters.Mode;
  if ((mode == FilterMode::Count || mode == FilterMode::AtLeast) && parameters.Count < 1)
  {
    throw Error("Count is " + std::to_string(parameters.Count) +
                ": each node must keep at least one particle; set it to 1 or more.");
  }
  if ((mode == FilterMode::Interval || mode == FilterMode::AtLeast) &&
      !(parameters.Low <= parameters.High))
  {
    throw Error("the interval [" + std::to_string(parameters.Low) + ", " +
                std::to_string(parameters.High) + "] is empty; give Low <= High.");
  }
  if (mode == FilterMode::NonPlanar && !parameters.RestParticles)
  {
    throw Error("internal: NonPlanar needs the particles' rest positions");
  }
  if (mode == FilterMode::InsideVolume && (!parameters.AllowedOffsets || !parameters.Allowed))
  {
    throw Error("internal: InsideVolume needs the particles inside each node's volumes");
  }
  if (input.Coefficients)
  {
    for (std::size_t j = 0; j < input.NumberOfParticles; ++j)
    {
      if (!(input.Coefficients[j] > 0.0) || !std::isfinite(input.Coefficients[j]))
      {
        throw Error("particle " + std::to_string(j) + " has influence coefficient " +
                    std::to_string(input.Coefficients[j]) +
                    ": coefficients multiply the weights and must be finite and > 0.");
      }
    }
  }
}
} // namespace

int FilterWidth(const FilterInput& input, const FilterParameters& parameters)
{
  switch (parameters.Mode)
  {
    case FilterMode::Count:
      return parameters.Count;
    case FilterMode::NonPlanar:
      return 4;
    default:
      return std::max(
        input.FloodWidth, parameters.Mode == FilterMode::AtLeast ? parameters.Count : 0);
  }
}

void Select(const FilterInput& input,
  const FilterParameters& parameters,
  std::int64_t* ids,
  double* weights)
{
  CheckParameters(input, parameters);
  const int width = FilterWidth(input, parameters);
  const std::int64_t n = static_cast<std::int64_t>(input.NumberOfNodes);
#pragma omp parallel if (n > mgm::ParallelThreshold)
  {
    std::vector<std::pair<double, std::int64_t>> candidates, kept;
    std::vector<std::int64_t> order;
#pragma omp for schedule(static)
    for (std::int64_t node = 0; node < n; ++node)
    {
      candidates.clear();
      for (int k = 0; k < input.FloodWidth; ++k)
      {
        const std::int64_t j = input.FloodIds[node * input.FloodWidth + k];
        if (j >= 0)
        {
          const double c = input.Coefficients ? input.Coefficients[j] : 1.0;
          candidates.emplace_back(input.FloodWeights[node * input.FloodWidth + k] * c, j);
        }
      }
      std::sort(candidates.begin(), candidates.end());
      kept.clear();
      switch (parameters.Mode)
      {
        case FilterMode::Count:
          kept.assign(candidates.begin(),
            candidates.begin() + std::min<std::size_t>(candidates.size(), parameters.Count));
          break;
        case FilterMode::Interval:
        case FilterMode::AtLeast:
        {
          const double offset =
            parameters.Relative && !candidates.empty() ? candidates[0].first : 0.0;
          for (std::size_t k = 0; k < candidates.size(); ++k)
          {
            const double w = candidates[k].first - offset;
            const bool inside = w >= parameters.Low && w <= parameters.High;
            const bool needed = parameters.Mode == FilterMode::AtLeast &&
                                k < static_cast<std::size_t>(parameters.Count);
            if (inside || needed)
            {
              kept.push_back(candidates[k]);
            }
          }
          break;
        }
        case FilterMode::NonPlanar:
        {
          order.clear();
          for (const auto& c : candidates)
          {
            order.push_back(c.second);
          }
          std::int64_t picked[4];
          const int found = PickNonPlanar(parameters.RestParticles, order, picked);
          for (const auto& c : candidates)
          {
            if (std::find(picked, picked + found, c.second) != picked + found)
            {
              kept.push_back(c);
            }
          }
          break;
        }
        case FilterMode::InsideVolume:
        {
          const std::int64_t* begin = parameters.Allowed + parameters.AllowedOffsets[node];
          const std::int64_t* end = parameters.Allowed + parameters.AllowedOffsets[node + 1];
          for (const auto& c : candidates)
          {
            if (std::binary_search(begin, end, c.second))
            {
              kept.push_back(c);
            }
          }
          break;
        }
      }
      for (int k = 0; k < width; ++k)
      {
        const bool present = static_cast<std::size_t>(k) < kept.size();
        ids[node * width + k] = present ? kept[k].second : -1;
        weights[node * width + k] = present ? kept[k].first : -1.0;
      }
    }
  }
}

void NodeParticleSet(
  const std::int64_t* ids, std::size_t node, int width, std::vector<std::int64_t>& set)
{
  set.assign(ids + node * width, ids + (node + 1) * width);
  set.erase(std::remove(set.begin(), set.end(), -1), set.end());
  std::sort(set.begin(), set.end());
}

std::int64_t LabelClusters(const std::int64_t* ids,
  std::size_t numberOfNodes,
  int width,
  std::int64_t* clusters)
{
  // the distinct sets, then their ids in ascending order of the sets (a numbering that does
  // not depend on the nodes' order, so that the pieces of a split mesh can share it)
  std::map<std::vector<std::int64_t>, std::int64_t> labels;
  std::vector<std::int64_t> key;
  for (int pass = 0; pass < 2; ++pass)
  {
    for (std::size_t node = 0; node < numberOfNodes; ++node)
    {
      NodeParticleSet(ids, node, width, key);
      if (pass == 0)
      {
        labels.emplace(key, 0);
      }
      else
      {
        clusters[node] = labels.find(key)->second;
      }
    }
    std::int64_t label = 0;
    for (auto& entry : labels)
    {
      entry.second = pass == 0 ? label++ : entry.second;
    }
  }
  return static_cast<std::int64_t>(labels.size());
}
} // namespace mgm
