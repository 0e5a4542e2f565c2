// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMMotionMapping.h"
#include "MGMError.h"

namespace mgm
{
void MapDisplacements(MotionMethod method,
  const double* restNodes,
  std::size_t numberOfNodes,
  const std::int64_t* ids,
  int width,
  const double* restParticles,
  const double* currentParticles,
  double* movedNodes,
  double* displacements)
{
  const int used = method == MotionMethod::Translation ? 1 : width;
  const std::int64_t n = static_cast<std::int64_t>(numberOfNodes);
#pragma omp parallel for schedule(static) if (n > mgm::ParallelThreshold)
  for (std::int64_t node = 0; node < n; ++node)
  {
    double d[3] = { 0.0, 0.0, 0.0 };
    int count = 0;
    for (int k = 0; k < used; ++k)
    {
      const std::int64_t j = ids[node * width + k];
      if (j < 0)
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        d[c] += currentParticles[3 * j + c] - restParticles[3 * j + c];
      }
      ++count;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double dc = count ? d[c] / count : 0.0;
      movedNodes[3 * node + c] = restNodes[3 * node + c] + dc;
      if (displacements)
      {
        displacements[3 * node + c] = dc;
      }
    }
  }
}
} // namespace mgm
