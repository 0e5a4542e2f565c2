// SPDX-License-Identifier: GPL-3.0-or-later
// The "4 non-planar particles" rule of Table 1 (declared in MGMFilter.h), with CGAL's
// exact predicates: a degenerate (coplanar) quadruple is never taken for a valid one.
#include "MGMFilter.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace mgm
{
int PickNonPlanar(const double* restParticles,
  const std::vector<std::int64_t>& candidates,
  std::int64_t picked[4])
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  auto point = [&](std::int64_t j)
  { return Point(restParticles[3 * j], restParticles[3 * j + 1], restParticles[3 * j + 2]); };
  int found = 0;
  Point p[3];
  for (std::int64_t j : candidates)
  {
    const Point q = point(j);
    bool accept = false;
    switch (found)
    {
      case 0:
        accept = true;
        break;
      case 1:
        accept = q != p[0];
        break;
      case 2:
        accept = !CGAL::collinear(p[0], p[1], q);
        break;
      default:
        accept = CGAL::orientation(p[0], p[1], p[2], q) != CGAL::COPLANAR;
        break;
    }
    if (accept)
    {
      if (found < 3)
      {
        p[found] = q;
      }
      picked[found++] = j;
      if (found == 4)
      {
        break;
      }
    }
  }
  return found;
}
} // namespace mgm
