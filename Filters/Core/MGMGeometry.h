// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMGeometry.h
 * @brief Small geometric helpers shared by the core and the wrappers.
 */
#ifndef MGMGeometry_h
#define MGMGeometry_h

#include <cmath>

namespace mgm
{
/// Euclidean distance between two points given as xyz.
inline double Distance(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
} // namespace mgm

#endif
