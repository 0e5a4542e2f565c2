// SPDX-License-Identifier: GPL-3.0-or-later
// The "4 non-planar particles" rule of Table 1 (declared in MGMFilter.h). CGAL's exact
// predicates refuse an exactly degenerate quadruple; the relative tolerance refuses one
// that rounding makes barely not degenerate (three lattice points on a diagonal written
// to 9 digits), whose barycentric coordinates would grow as the inverse of its flatness.
#include "MGMFilter.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace mgm
{
namespace
{
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
using Vector = CGAL::Exact_predicates_inexact_constructions_kernel::Vector_3;

double LongestSquaredEdge(const Point* p, int n)
{
  double longest = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      longest = std::max(longest, CGAL::squared_distance(p[a], p[b]));
  return longest;
}

/// p[0..2] not collinear, and their triangle not flatter than the tolerance.
bool Spans2(const Point* p)
{
  if (CGAL::collinear(p[0], p[1], p[2]))
    return false;
  const double twiceArea =
    std::sqrt(CGAL::cross_product(p[1] - p[0], p[2] - p[0]).squared_length());
  return twiceArea > NonPlanarTolerance * LongestSquaredEdge(p, 3);
}

/// p[0..3] not coplanar, and their tetrahedron not flatter than the tolerance.
bool Spans3(const Point* p)
{
  if (CGAL::orientation(p[0], p[1], p[2], p[3]) == CGAL::COPLANAR)
    return false;
  const double sixVolume = std::abs(CGAL::determinant(p[1] - p[0], p[2] - p[0], p[3] - p[0]));
  return sixVolume > NonPlanarTolerance * std::pow(LongestSquaredEdge(p, 4), 1.5);
}
} // namespace

int PickNonPlanar(const double* restParticles,
  const std::vector<std::int64_t>& candidates,
  std::int64_t picked[4])
{
  auto point = [&](std::int64_t j)
  { return Point(restParticles[3 * j], restParticles[3 * j + 1], restParticles[3 * j + 2]); };
  int found = 0;
  Point p[4];
  for (std::int64_t j : candidates)
  {
    p[found] = point(j);
    const bool accept = found == 0   ? true
                        : found == 1 ? p[1] != p[0]
                        : found == 2 ? Spans2(p)
                                     : Spans3(p);
    if (accept)
    {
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
