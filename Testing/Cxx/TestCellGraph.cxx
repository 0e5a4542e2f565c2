// SPDX-License-Identifier: GPL-3.0-or-later
// The cell graphs of paper 4.1.1 against brute-force adjacency written here.
#include "MGMCellGraph.h"
#include "MGMError.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace
{
std::set<std::pair<std::int64_t, std::int64_t>> Arcs(const mgm::Graph& g)
{
  std::set<std::pair<std::int64_t, std::int64_t>> arcs;
  for (std::size_t v = 0; v < g.NumberOfNodes(); ++v)
  {
    EXPECT_TRUE(
      std::is_sorted(g.Targets.begin() + g.Offsets[v], g.Targets.begin() + g.Offsets[v + 1]));
    for (std::int64_t a = g.Offsets[v]; a < g.Offsets[v + 1]; ++a)
    {
      arcs.emplace(static_cast<std::int64_t>(v), g.Targets[a]);
    }
  }
  return arcs;
}

/// Brute force: sets of shared points between cells, and the cells' edges and faces.
struct Reference
{
  std::vector<std::set<std::int64_t>> CellPoints;
  std::vector<std::set<std::pair<std::int64_t, std::int64_t>>> CellEdges;
  std::vector<std::set<std::set<std::int64_t>>> CellFaces;

  explicit Reference(const mgm::VolumeCells& cells)
  {
    for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
    {
      std::set<std::int64_t> points;
      std::set<std::pair<std::int64_t, std::int64_t>> edges;
      std::set<std::set<std::int64_t>> faces;
      for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
      {
        std::set<std::int64_t> face;
        const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
        for (std::int64_t i = b; i < e; ++i)
        {
          const std::int64_t p = cells.FacePoints[i], q = cells.FacePoints[i + 1 < e ? i + 1 : b];
          points.insert(p);
          face.insert(p);
          edges.emplace(std::min(p, q), std::max(p, q));
        }
        faces.insert(face);
      }
      CellPoints.push_back(points);
      CellEdges.push_back(edges);
      CellFaces.push_back(faces);
    }
  }
};

template<typename Adjacent>
std::set<std::pair<std::int64_t, std::int64_t>> BrutePairs(std::size_t n, Adjacent adjacent)
{
  std::set<std::pair<std::int64_t, std::int64_t>> arcs;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b && adjacent(a, b))
        arcs.emplace(a, b);
  return arcs;
}
} // namespace

class CellGraph : public ::testing::TestWithParam<bool>
{
};

TEST_P(CellGraph, EveryPairMatchesBruteForce)
{
  const mgm::VolumeCells cells = mgm::test::Box(3, 2, 2, GetParam());
  const Reference ref(cells);
  const std::size_t nc = cells.NumberOfCells(), np = cells.NumberOfPoints;
  auto shareCount = [&](std::size_t a, std::size_t b)
  {
    std::vector<std::int64_t> common;
    std::set_intersection(ref.CellPoints[a].begin(),
      ref.CellPoints[a].end(),
      ref.CellPoints[b].begin(),
      ref.CellPoints[b].end(),
      std::back_inserter(common));
    return common;
  };
  auto inSomeCell = [&](auto test)
  {
    return [&, test](std::size_t a, std::size_t b)
    {
      for (std::size_t c = 0; c < nc; ++c)
        if (test(c, static_cast<std::int64_t>(a), static_cast<std::int64_t>(b)))
          return true;
      return false;
    };
  };
  // vertices through edges, faces, volumes
  EXPECT_EQ(Arcs(mgm::BuildCellGraph(cells, 0, 1)),
    BrutePairs(np,
      inSomeCell(
        [&](std::size_t c, std::int64_t a, std::int64_t b) {
          return ref.CellEdges[c].count({ std::min(a, b), std::max(a, b) }) > 0;
        })));
  EXPECT_EQ(Arcs(mgm::BuildCellGraph(cells, 0, 2)),
    BrutePairs(np,
      inSomeCell(
        [&](std::size_t c, std::int64_t a, std::int64_t b)
        {
          for (const auto& f : ref.CellFaces[c])
            if (f.count(a) && f.count(b))
              return true;
          return false;
        })));
  EXPECT_EQ(Arcs(mgm::BuildCellGraph(cells, 0, 3)),
    BrutePairs(np,
      inSomeCell([&](std::size_t c, std::int64_t a, std::int64_t b)
        { return ref.CellPoints[c].count(a) && ref.CellPoints[c].count(b); })));
  // volumes through vertices, edges, faces
  EXPECT_EQ(Arcs(mgm::BuildCellGraph(cells, 3, 0)),
    BrutePairs(nc, [&](std::size_t a, std::size_t b) { return !shareCount(a, b).empty(); }));
  EXPECT_EQ(Arcs(mgm::BuildCellGraph(cells, 3, 1)),
    BrutePairs(nc,
      [&](std::size_t a, std::size_t b)
      {
        for (const auto& e : ref.CellEdges[a])
          if (ref.CellEdges[b].count(e))
            return true;
        return false;
      }));
  EXPECT_EQ(Arcs(mgm::BuildCellGraph(cells, 3, 2)),
    BrutePairs(nc,
      [&](std::size_t a, std::size_t b)
      {
        for (const auto& f : ref.CellFaces[a])
          if (ref.CellFaces[b].count(f))
            return true;
        return false;
      }));
}

INSTANTIATE_TEST_SUITE_P(HexahedraAndTetrahedra, CellGraph, ::testing::Values(false, true));

TEST(CellGraphErrors, RefusesAPairOutsideThePaper)
{
  const mgm::VolumeCells cells = mgm::test::Box(1, 1, 1, false);
  EXPECT_THROW(mgm::BuildCellGraph(cells, 0, 0), mgm::Error);
  EXPECT_THROW(mgm::BuildCellGraph(cells, 3, 3), mgm::Error);
  EXPECT_THROW(mgm::BuildCellGraph(cells, 1, 2), mgm::Error);
}

TEST(CellGraphComponents, CountsSeparatePieces)
{
  mgm::Graph g;
  g.Offsets = { 0, 1, 2, 2, 3, 4 };
  g.Targets = { 1, 0, 4, 3 }; // {0,1}, {2}, {3,4}
  std::int64_t count = 0;
  const auto label = mgm::ConnectedComponents(g, count);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(label, (std::vector<std::int64_t>{ 0, 0, 1, 2, 2 }));
}

TEST(CellGraphCells, CellPointsOfFourTrianglesAsTheFacesNameThem)
{
  // tetrahedra (VTK's face order, and shuffled faces), a degenerate one (a repeated id),
  // four triangles naming five points (a broken polyhedron), and random tetrahedral boxes:
  // always the faces' distinct points, ascending (the Reference's sets)
  mgm::VolumeCells cells;
  auto add = [&](std::vector<std::vector<std::int64_t>> faces)
  {
    for (const auto& face : faces)
    {
      cells.FacePoints.insert(cells.FacePoints.end(), face.begin(), face.end());
      cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
    }
    cells.CellFaceOffsets.push_back(static_cast<std::int64_t>(cells.FaceOffsets.size() - 1));
  };
  add({ { 7, 3, 9 }, { 3, 5, 9 }, { 5, 7, 9 }, { 7, 5, 3 } });
  add({ { 5, 7, 9 }, { 7, 5, 3 }, { 7, 3, 9 }, { 3, 5, 9 } });
  add({ { 7, 7, 9 }, { 7, 5, 9 }, { 5, 7, 9 }, { 7, 5, 7 } });
  add({ { 1, 2, 3 }, { 1, 2, 3 }, { 1, 4, 6 }, { 2, 3, 4 } });
  add({ { 1, 2, 3 }, { 2, 3, 4 }, { 1, 4, 6 }, { 3, 4, 6 } });
  cells.NumberOfPoints = 10;
  const Reference reference(cells);
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    const std::vector<std::int64_t> expected(
      reference.CellPoints[c].begin(), reference.CellPoints[c].end());
    EXPECT_EQ(cells.CellPoints(c), expected) << "cell " << c;
  }
  EXPECT_EQ(cells.CellPoints(0), (std::vector<std::int64_t>{ 3, 5, 7, 9 }));
  EXPECT_EQ(cells.CellPoints(2), (std::vector<std::int64_t>{ 5, 7, 9 }));
  EXPECT_EQ(cells.CellPoints(4), (std::vector<std::int64_t>{ 1, 2, 3, 4, 6 }));
  for (bool tetrahedra : { true, false })
  {
    const mgm::VolumeCells box = mgm::test::Box(3, 2, 2, tetrahedra);
    const Reference boxReference(box);
    for (std::size_t c = 0; c < box.NumberOfCells(); ++c)
    {
      const std::vector<std::int64_t> expected(
        boxReference.CellPoints[c].begin(), boxReference.CellPoints[c].end());
      EXPECT_EQ(box.CellPoints(c), expected) << "box cell " << c;
    }
  }
}
