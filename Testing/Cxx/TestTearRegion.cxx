// SPDX-License-Identifier: GPL-3.0-or-later
// A tear made on the region it visits (MGMTearRegion.h) is the tear of the whole mesh:
// after every tear of a sequence, the mesh written back from the regions equals the mesh
// torn whole, in every array and in each point's neighbours; the regions stay smaller than
// the mesh, and grow where the tear reaches past them (an ill-defined frontier's remap).
// A region merged from the parts of pieces equals the region cut from the whole mesh.
#include "MGMTearPieces.h"
#include "MGMTearTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace
{
/// Every array of the two meshes, and each point's neighbours, equal.
void ExpectSameMesh(const mgm::TearingMesh& a, const mgm::TearingMesh& b, const std::string& when)
{
  SCOPED_TRACE(when);
  ASSERT_EQ(a.NumberOfPoints(), b.NumberOfPoints());
  EXPECT_EQ(a.Cells.CellFaceOffsets, b.Cells.CellFaceOffsets);
  EXPECT_EQ(a.Cells.FaceOffsets, b.Cells.FaceOffsets);
  EXPECT_EQ(a.Cells.FacePoints, b.Cells.FacePoints);
  EXPECT_EQ(a.Alive, b.Alive);
  EXPECT_EQ(a.SourceCell, b.SourceCell);
  EXPECT_EQ(a.SourcePoint, b.SourcePoint);
  EXPECT_EQ(a.Rest, b.Rest);
  EXPECT_EQ(a.Ids, b.Ids);
  EXPECT_EQ(a.Weights, b.Weights);
  EXPECT_EQ(a.Changed, b.Changed);
  EXPECT_EQ(a.FaceCrack, b.FaceCrack);
  ASSERT_EQ(a.Inserted.size(), b.Inserted.size());
  for (auto x = a.Inserted.begin(), y = b.Inserted.begin(); x != a.Inserted.end(); ++x, ++y)
  {
    EXPECT_EQ(x->first, y->first);
    EXPECT_EQ(x->second.A, y->second.A);
    EXPECT_EQ(x->second.B, y->second.B);
    EXPECT_EQ(x->second.T, y->second.T);
  }
  std::size_t differ = 0;
  for (std::size_t v = 0; v < a.NumberOfPoints(); ++v)
  {
    differ += a.EdgeNeighbours(static_cast<std::int64_t>(v)) !=
              b.EdgeNeighbours(static_cast<std::int64_t>(v));
  }
  EXPECT_EQ(differ, 0u) << "points whose neighbours differ";
}

void ExpectSameResult(const mgm::TearResult& a, const mgm::TearResult& b)
{
  EXPECT_EQ(a.Type, b.Type);
  EXPECT_EQ(a.SourceCells, b.SourceCells);
  EXPECT_EQ(a.SplitCells, b.SplitCells);
  EXPECT_EQ(a.Inserted, b.Inserted);
  EXPECT_EQ(a.FrontierPoints, b.FrontierPoints);
  EXPECT_EQ(a.Duplicated, b.Duplicated);
  EXPECT_EQ(a.ChangedPoints, b.ChangedPoints);
  EXPECT_EQ(a.Copies, b.Copies);
}

class TearRegion : public ::testing::TestWithParam<bool> // tetrahedra or hexahedra
{
};
} // namespace

TEST_P(TearRegion, ASequenceOfTearsOnRegionsIsTheWholeMeshsTears)
{
  const std::uint32_t seed = mgm::test::Seed(11);
  std::mt19937 rng(seed);
  const std::size_t np = 40;
  const auto particles = mgm::test::RandomPoints(np, rng, 0.5, 11.5);
  const mgm::TearingMesh start =
    mgm::test::TearingBox(12, 12, 12, GetParam(), particles, rng, GetParam() ? 0.2 : 0.0, 0.3);
  mgm::TearingMesh whole = start, byRegions = start;
  // one-pair tears (cracks inside the volume) and group tears (cuts across a frontier)
  std::vector<std::pair<std::vector<std::int64_t>, std::vector<std::int64_t>>> tears;
  for (const auto& pair : mgm::NeighbourPairs(start, particles.data()))
  {
    if ((pair.A * 7 + pair.B) % 9 == 0)
    {
      tears.push_back({ { pair.A }, { pair.B } });
    }
  }
  tears.push_back({ { 0, 1, 2 }, { 3, 4 } });
  tears.push_back({ { 5 }, { 6, 7, 8, 9 } });
  tears.push_back({ { 10, 11 }, { 12 } });
  ASSERT_GT(tears.size(), 6u);
  std::size_t smaller = 0, grown = 0, changed = 0;
  for (std::size_t t = 0; t < tears.size(); ++t)
  {
    const auto& groups = tears[t];
    const mgm::TearResult a = whole.Tear(groups.first, groups.second, particles.data());
    mgm::TearRegionStatistics statistics;
    const mgm::TearResult b =
      mgm::TearByRegions(byRegions, groups.first, groups.second, particles.data(), &statistics);
    ExpectSameResult(a, b);
    ExpectSameMesh(whole, byRegions, "after tear " + std::to_string(t));
    smaller += statistics.Cells < start.Cells.NumberOfCells();
    grown += statistics.Attempts > 1;
    changed += !a.ChangedPoints.empty();
  }
  std::cout << tears.size() << " tears: " << changed << " changed the mesh, " << smaller
            << " on a region smaller than the mesh, " << grown << " on a grown region" << std::endl;
  EXPECT_GT(changed, tears.size() / 2);
  EXPECT_GT(smaller, tears.size() / 2) << "the regions are the tears' neighbourhoods";
}

TEST_P(TearRegion, AnIllDefinedFrontierGrowsItsRegion)
{
  mgm::test::Seed(0);
  std::mt19937 rng(0);
  // a third particle's area between the two: the remap grows through it (Figure 5.2),
  // past the first region
  const std::vector<double> particles = { 0.0, 1.0, 1.0, 12.0, 1.0, 1.0, 6.0, 1.0, 1.0 };
  const mgm::TearingMesh start =
    mgm::test::TearingBox(12, 2, 2, GetParam(), particles, rng, 0.0, 0.0);
  mgm::TearingMesh whole = start, byRegions = start;
  const mgm::TearResult a = whole.Tear(0, 1, particles.data());
  mgm::TearRegionStatistics statistics;
  const mgm::TearResult b =
    mgm::TearByRegions(byRegions, { 0 }, { 1 }, particles.data(), &statistics);
  EXPECT_EQ(a.Type, mgm::Frontier::Remapped);
  ExpectSameResult(a, b);
  ExpectSameMesh(whole, byRegions, "after the remapped tear");
  EXPECT_GT(statistics.Attempts, 1) << "the first region holds the areas and one ring only";
}

TEST_P(TearRegion, PartsOfPiecesMergeIntoTheRegion)
{
  const std::uint32_t seed = mgm::test::Seed(5);
  std::mt19937 rng(seed);
  const auto particles = mgm::test::RandomPoints(6, rng, 0.5, 5.5);
  mgm::TearingMesh mesh = mgm::test::TearingBox(6, 6, 6, GetParam(), particles, rng, 0.0, 0.3);
  mesh.Tear(0, 1, particles.data()); // a torn mesh: new points, dead cells, cracks
  const std::vector<std::int64_t> cells = mgm::RegionCells(mesh, { 2, 3 }, 1);
  const mgm::TearRegionPart region = mgm::CutRegion(mesh, cells);
  ASSERT_GT(region.NumberOfCells(), 0u);
  // three pieces: cells dealt out by a seeded draw, each piece a mesh of its own with its
  // points and cells numbered locally (ascending with the whole mesh's)
  std::vector<mgm::TearRegionPart> parts;
  std::uniform_int_distribution<int> draw(0, 2);
  std::vector<int> owner(mesh.Cells.NumberOfCells());
  for (int& o : owner)
    o = draw(rng);
  for (int r = 0; r < 3; ++r)
  {
    const mgm::test::TearingPiece piece = mgm::test::PieceOfMesh(mesh, owner, r);
    std::vector<std::int64_t> pieceCells; // the region's cells on the piece
    for (std::size_t k = 0; k < piece.Numbering.WholeCell.size(); ++k)
      if (std::binary_search(cells.begin(), cells.end(), piece.Numbering.WholeCell[k]))
        pieceCells.push_back(static_cast<std::int64_t>(k));
    parts.push_back(mgm::CutRegion(*piece.Mesh,
      pieceCells,
      piece.Numbering.WholePoint,
      piece.Numbering.WholeCell,
      region.Points));
  }
  const mgm::TearRegionPart merged = mgm::MergeRegionParts(parts);
  EXPECT_EQ(merged.Points, region.Points);
  EXPECT_EQ(merged.Rest, region.Rest);
  EXPECT_EQ(merged.Ids, region.Ids);
  EXPECT_EQ(merged.Weights, region.Weights);
  EXPECT_EQ(merged.SourcePoint, region.SourcePoint);
  EXPECT_EQ(merged.Changed, region.Changed);
  EXPECT_EQ(merged.Rim, region.Rim);
  EXPECT_EQ(merged.Cells, region.Cells);
  EXPECT_EQ(merged.Faces.CellFaceOffsets, region.Faces.CellFaceOffsets);
  EXPECT_EQ(merged.Faces.FaceOffsets, region.Faces.FaceOffsets);
  EXPECT_EQ(merged.Faces.FacePoints, region.Faces.FacePoints);
  EXPECT_EQ(merged.SourceCell, region.SourceCell);
  EXPECT_EQ(merged.FaceCrack, region.FaceCrack);
  ASSERT_EQ(merged.Edges.size(), region.Edges.size());
  for (std::size_t v = 0; v < merged.Edges.size(); ++v)
    EXPECT_TRUE(merged.Edges[v].A == region.Edges[v].A && merged.Edges[v].B == region.Edges[v].B &&
                merged.Edges[v].T == region.Edges[v].T);
  EXPECT_GT(std::count(region.Rim.begin(), region.Rim.end(), 1), 0) << "the region has a rim";
}

INSTANTIATE_TEST_SUITE_P(HexahedraAndTetrahedra,
  TearRegion,
  ::testing::Values(false, true),
  [](const ::testing::TestParamInfo<bool>& info)
  { return info.param ? "Tetrahedra" : "Hexahedra"; });
