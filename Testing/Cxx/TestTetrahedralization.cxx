// SPDX-License-Identifier: GPL-3.0-or-later
// TetGen tetrahedralization: the tetrahedra fill exactly the volume the surface encloses.
#include "MGMError.h"
#include "MGMTetrahedralization.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
/// A closed, outward-oriented box surface: 8 points, 12 triangles.
void Box(double sx,
  double sy,
  double sz,
  double ox,
  std::vector<double>& points,
  std::vector<std::int64_t>& triangles)
{
  const std::int64_t base = static_cast<std::int64_t>(points.size() / 3);
  for (int i = 0; i < 8; ++i)
  {
    points.insert(points.end(), { ox + sx * (i & 1), sy * ((i >> 1) & 1), sz * ((i >> 2) & 1) });
  }
  const std::int64_t quads[6][4] = {
    { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 }
  };
  for (const auto& q : quads)
  {
    triangles.insert(triangles.end(),
      { base + q[0], base + q[1], base + q[2], base + q[0], base + q[2], base + q[3] });
  }
}

double TetrahedronVolume(const double* a, const double* b, const double* c, const double* d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
           u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6.0;
}
} // namespace

TEST(Tetrahedralization, FillsTheBoxVolume)
{
  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  Box(2.0, 1.0, 3.0, 0.0, points, triangles);
  // The preserved surface keeps the 8 corners; refining to a volume bound needs points
  // on the faces too (a box's tetrahedra all touch its boundary), so not preserved there.
  for (double maximumVolume : { -1.0, 0.05 })
  {
    mgm::TetrahedralizationParameters parameters;
    parameters.MaximumVolume = maximumVolume;
    parameters.PreserveSurface = maximumVolume < 0;
    const mgm::TetrahedralMesh mesh = mgm::Tetrahedralize(points, triangles, parameters);
    const std::size_t n = mesh.Tetrahedra.size() / 4;
    ASSERT_GT(n, 0u);
    double total = 0.0, largest = 0.0;
    for (std::size_t t = 0; t < n; ++t)
    {
      const std::int64_t* c = &mesh.Tetrahedra[4 * t];
      const double v = std::abs(TetrahedronVolume(&mesh.Points[3 * c[0]],
        &mesh.Points[3 * c[1]],
        &mesh.Points[3 * c[2]],
        &mesh.Points[3 * c[3]]));
      ASSERT_GT(v, 0.0) << "tetrahedron " << t << " is flat";
      total += v;
      largest = std::max(largest, v);
    }
    EXPECT_NEAR(total, 6.0, 1e-12);
    if (parameters.PreserveSurface)
    {
      EXPECT_EQ(mesh.Points.size(), points.size()) << "a point was added on the preserved surface";
    }
    if (maximumVolume > 0)
    {
      EXPECT_LE(largest, maximumVolume * (1 + 1e-9));
      EXPECT_GT(n, 6.0 / maximumVolume);
    }
  }
}

TEST(Tetrahedralization, SelfIntersectionIsReported)
{
  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  Box(1.0, 1.0, 1.0, 0.0, points, triangles);
  Box(1.0, 1.0, 1.0, 0.5, points, triangles); // overlaps the first box
  try
  {
    mgm::Tetrahedralize(points, triangles, mgm::TetrahedralizationParameters());
    FAIL() << "two overlapping boxes were tetrahedralized";
  }
  catch (const mgm::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("intersects itself"), std::string::npos) << e.what();
  }
}

TEST(Tetrahedralization, RejectsTooSmallOrBrokenInput)
{
  EXPECT_THROW(mgm::Tetrahedralize({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2 }, {}), mgm::Error);
  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  Box(1.0, 1.0, 1.0, 0.0, points, triangles);
  triangles[5] = 42;
  EXPECT_THROW(mgm::Tetrahedralize(points, triangles, {}), mgm::Error);
}
