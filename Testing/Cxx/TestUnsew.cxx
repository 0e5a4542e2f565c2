// SPDX-License-Identifier: GPL-3.0-or-later
// Unsewing (paper 4.3, Figure 4.1): a cut across the mesh splits it, an inner crack does not;
// duplicated points are the cut's vertices (less a crack's tip); volumes are unchanged.
#include "MGMTestUtilities.h"
#include "MGMUnsew.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace
{
/// Grid coordinates of a point of mgm::test::Box(nx, ny, nz).
std::array<int, 3> Coordinates(std::int64_t id, int nx, int ny)
{
  return { static_cast<int>(id % (nx + 1)),
    static_cast<int>((id / (nx + 1)) % (ny + 1)),
    static_cast<int>(id / ((nx + 1) * (ny + 1))) };
}

/// Keys of the faces all of whose points satisfy `inside`.
template<typename Inside>
std::vector<std::array<std::int64_t, 3>> FacesWhere(const mgm::VolumeCells& cells, Inside inside)
{
  std::set<std::array<std::int64_t, 3>> keys;
  for (std::size_t f = 0; f + 1 < cells.FaceOffsets.size(); ++f)
  {
    bool all = true;
    for (std::int64_t i = cells.FaceOffsets[f]; i < cells.FaceOffsets[f + 1]; ++i)
      all = all && inside(cells.FacePoints[i]);
    if (all)
      keys.insert(mgm::FaceKey(cells, static_cast<std::int64_t>(f)));
  }
  return { keys.begin(), keys.end() };
}

/// Sum of the cells' volumes (tetrahedra of each face fanned to the cell's first point).
double Volume(const mgm::VolumeCells& cells,
  const std::vector<std::int64_t>& source,
  int nx,
  int ny)
{
  auto x = [&](std::int64_t id)
  {
    const auto c = Coordinates(source[id], nx, ny);
    return std::array<double, 3>{ double(c[0]), double(c[1]), double(c[2]) };
  };
  double total = 0;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    const auto apex = x(cells.CellPoints(c)[0]);
    for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
    {
      const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
      const auto p0 = x(cells.FacePoints[b]);
      for (std::int64_t i = b + 1; i + 1 < e; ++i)
      {
        const auto p1 = x(cells.FacePoints[i]), p2 = x(cells.FacePoints[i + 1]);
        double u[3], v[3], w[3];
        for (int k = 0; k < 3; ++k)
        {
          u[k] = p0[k] - apex[k];
          v[k] = p1[k] - apex[k];
          w[k] = p2[k] - apex[k];
        }
        total += std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                          u[2] * (v[0] * w[1] - v[1] * w[0])) /
                 6.0;
      }
    }
  }
  return total;
}

void ExpectEveryPointUsed(const mgm::UnsewResult& r)
{
  std::vector<char> used(r.Cells.NumberOfPoints, 0);
  for (std::int64_t id : r.Cells.FacePoints)
    used[id] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "a point no cell uses";
}
} // namespace

class Unsew : public ::testing::TestWithParam<bool>
{
};

TEST_P(Unsew, ACutAcrossTheMeshSplitsIt)
{
  const int nx = 4, ny = 2, nz = 2;
  const mgm::VolumeCells cells = mgm::test::Box(nx, ny, nz, GetParam());
  const auto cut =
    FacesWhere(cells, [&](std::int64_t id) { return Coordinates(id, nx, ny)[0] == 2; });
  const mgm::UnsewResult r = mgm::UnsewFaces(cells, cut);
  EXPECT_EQ(r.Duplicated, static_cast<std::size_t>((ny + 1) * (nz + 1))) << "the plane's vertices";
  for (std::size_t p = cells.NumberOfPoints; p < r.SourcePoint.size(); ++p)
    EXPECT_EQ(Coordinates(r.SourcePoint[p], nx, ny)[0], 2);
  std::int64_t fragments = 0;
  mgm::CellFragments(r.Cells, fragments);
  EXPECT_EQ(fragments, 2);
  std::vector<std::int64_t> identity(cells.NumberOfPoints);
  for (std::size_t i = 0; i < identity.size(); ++i)
    identity[i] = static_cast<std::int64_t>(i);
  const double before = Volume(cells, identity, nx, ny),
               after = Volume(r.Cells, r.SourcePoint, nx, ny);
  EXPECT_NEAR(after, before, 1e-12 * before);
  EXPECT_NEAR(before, nx * ny * nz, 1e-12);
  ExpectEveryPointUsed(r);
}

TEST_P(Unsew, AnInnerCrackDuplicatesAllButItsTip)
{
  // the plane x = 2, cut only for y <= 1: a crack from the face y = 0 to the line y = 1
  const int nx = 4, ny = 2, nz = 2;
  const mgm::VolumeCells cells = mgm::test::Box(nx, ny, nz, GetParam());
  const auto cut = FacesWhere(cells,
    [&](std::int64_t id)
    {
      const auto c = Coordinates(id, nx, ny);
      return c[0] == 2 && c[1] <= 1;
    });
  const mgm::UnsewResult r = mgm::UnsewFaces(cells, cut);
  std::int64_t fragments = 0;
  mgm::CellFragments(r.Cells, fragments);
  EXPECT_EQ(fragments, 1) << "a crack does not split";
  EXPECT_EQ(r.Duplicated, static_cast<std::size_t>(nz + 1))
    << "the vertices at y = 0; the tip y = 1 stays";
  for (std::size_t p = cells.NumberOfPoints; p < r.SourcePoint.size(); ++p)
    EXPECT_EQ(Coordinates(r.SourcePoint[p], nx, ny)[1], 0);
  ExpectEveryPointUsed(r);
}

TEST_P(Unsew, ACrackInsideTheVolumeOpensOnlyInside)
{
  // a 6 x 4 x 4 box; the crack is the square x = 3, 1 <= y <= 3, 1 <= z <= 3: its 9 vertices,
  // of which only the centre (3, 2, 2) is away from the crack's rim
  const int nx = 6, ny = 4, nz = 4;
  const mgm::VolumeCells cells = mgm::test::Box(nx, ny, nz, GetParam());
  const auto cut = FacesWhere(cells,
    [&](std::int64_t id)
    {
      const auto c = Coordinates(id, nx, ny);
      return c[0] == 3 && c[1] >= 1 && c[1] <= 3 && c[2] >= 1 && c[2] <= 3;
    });
  const mgm::UnsewResult r = mgm::UnsewFaces(cells, cut);
  std::int64_t fragments = 0;
  mgm::CellFragments(r.Cells, fragments);
  EXPECT_EQ(fragments, 1);
  ASSERT_EQ(r.Duplicated, 1u);
  EXPECT_EQ(Coordinates(r.SourcePoint.back(), nx, ny), (std::array<int, 3>{ 3, 2, 2 }));
}

INSTANTIATE_TEST_SUITE_P(HexahedraAndTetrahedra, Unsew, ::testing::Values(false, true));
