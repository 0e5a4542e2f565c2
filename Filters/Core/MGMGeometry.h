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

/// Six times the signed volume of the tetrahedron (a, b, c, d): (b - a) . ((c - a) x (d - a)).
inline double TetrahedronDeterminant(const double* a,
  const double* b,
  const double* c,
  const double* d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

/// Signed volume of the tetrahedron (a, b, c, d): positive when d lies on the side of
/// the triangle (a, b, c) that its right-hand normal points to.
inline double TetrahedronVolume(const double* a, const double* b, const double* c, const double* d)
{
  return TetrahedronDeterminant(a, b, c, d) / 6.0;
}
} // namespace mgm

#endif
