// SPDX-License-Identifier: GPL-3.0-or-later
// Tearing (paper 4.3): a frontier between points splits the cells across it (Figure 4.2,
// Figure 6), one through shared points only unsews (Figure 4.1); volumes are kept, no
// piece is inverted, the copies are the frontier's points, each side keeps its particle;
// an inner frontier leaves an inner crack; ill-defined frontiers are remapped or refused.
#include "MGMCellSplit.h"
#include "MGMGeometry.h"
#include "MGMIndexMap.h"
#include "MGMTear.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace
{
struct Scene
{
  mgm::VolumeCells Cells;
  std::vector<double> Points;
  std::vector<double> Particles;
  std::vector<std::int64_t> Ids; // Width per point
  int Width = 1;
};

/// A box mesh with its points jittered (seeded), and the association of each point to its
/// nearest particle; points within `tie` of equidistant get both of the two nearest.
Scene MakeScene(int nx,
  int ny,
  int nz,
  bool tetrahedra,
  std::vector<double> particles,
  std::mt19937& rng,
  double jitter,
  double tie)
{
  Scene s;
  s.Cells = mgm::test::Box(nx, ny, nz, tetrahedra);
  s.Particles = std::move(particles);
  s.Width = 2;
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (std::size_t id = 0; id < s.Cells.NumberOfPoints; ++id)
  {
    const int g[3] = { static_cast<int>(id % (nx + 1)),
      static_cast<int>((id / (nx + 1)) % (ny + 1)),
      static_cast<int>(id / ((nx + 1) * (ny + 1))) };
    const int n[3] = { nx, ny, nz };
    for (int k = 0; k < 3; ++k)
    {
      const bool inner = g[k] > 0 && g[k] < n[k];
      s.Points.push_back(g[k] + (inner ? u(rng) : 0.0));
    }
  }
  const std::size_t np = s.Particles.size() / 3;
  for (std::size_t v = 0; v < s.Cells.NumberOfPoints; ++v)
  {
    std::vector<std::pair<double, std::int64_t>> d;
    for (std::size_t p = 0; p < np; ++p)
    {
      d.emplace_back(mgm::Distance(&s.Points[3 * v], &s.Particles[3 * p]), p);
    }
    std::sort(d.begin(), d.end());
    s.Ids.push_back(d[0].second);
    s.Ids.push_back(np > 1 && d[1].first - d[0].first < tie ? d[1].second : -1);
  }
  return s;
}

double SignedVolume(const mgm::TearingMesh& mesh, std::size_t c)
{
  const mgm::VolumeCells& cells = mesh.Cells;
  const double* apex = &mesh.Rest[3 * cells.CellPoints(c)[0]];
  double total = 0;
  for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
  {
    const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
    const double* p0 = &mesh.Rest[3 * cells.FacePoints[b]];
    for (std::int64_t i = b + 1; i + 1 < e; ++i)
    {
      const double* p1 = &mesh.Rest[3 * cells.FacePoints[i]];
      const double* p2 = &mesh.Rest[3 * cells.FacePoints[i + 1]];
      double a[3], u[3], v[3];
      for (int k = 0; k < 3; ++k)
      {
        a[k] = p0[k] - apex[k];
        u[k] = p1[k] - apex[k];
        v[k] = p2[k] - apex[k];
      }
      total += (a[0] * (u[1] * v[2] - u[2] * v[1]) - a[1] * (u[0] * v[2] - u[2] * v[0]) +
                 a[2] * (u[0] * v[1] - u[1] * v[0])) /
               6.0;
    }
  }
  return total;
}

double TotalVolume(const mgm::TearingMesh& mesh)
{
  double total = 0;
  for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
  {
    total += mesh.Alive[c] ? SignedVolume(mesh, c) : 0.0;
  }
  return total;
}

/// Points where cells meet that are not joined through a face holding the point: two
/// pieces pinned together at a point or along an edge (faces compared as point sets).
std::size_t PinnedPoints(const mgm::TearingMesh& mesh)
{
  const mgm::VolumeCells& cells = mesh.Cells;
  std::map<std::vector<std::int64_t>, std::vector<std::int64_t>> cellsOfFace;
  std::vector<std::vector<std::int64_t>> star(mesh.NumberOfPoints());
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (!mesh.Alive[c])
      continue;
    for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
    {
      std::vector<std::int64_t> face(cells.FacePoints.begin() + cells.FaceOffsets[f],
        cells.FacePoints.begin() + cells.FaceOffsets[f + 1]);
      std::sort(face.begin(), face.end());
      cellsOfFace[face].push_back(static_cast<std::int64_t>(c));
    }
    for (std::int64_t v : cells.CellPoints(c))
      star[v].push_back(static_cast<std::int64_t>(c));
  }
  std::size_t pinned = 0;
  for (std::size_t v = 0; v < star.size(); ++v)
  {
    // grow the group of the first cell through the faces holding v
    std::set<std::int64_t> reached{ star[v].empty() ? -1 : star[v][0] }, todo(reached);
    while (!star[v].empty() && !todo.empty())
    {
      const std::int64_t c = *todo.begin();
      todo.erase(todo.begin());
      for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
      {
        std::vector<std::int64_t> face(cells.FacePoints.begin() + cells.FaceOffsets[f],
          cells.FacePoints.begin() + cells.FaceOffsets[f + 1]);
        std::sort(face.begin(), face.end());
        if (!std::binary_search(face.begin(), face.end(), static_cast<std::int64_t>(v)))
          continue;
        for (std::int64_t d : cellsOfFace[face])
          if (reached.insert(d).second)
            todo.insert(d);
      }
    }
    pinned += !star[v].empty() && reached.size() != star[v].size();
  }
  return pinned;
}

/// The properties every tear must keep (issue 5): volume, orientation, no unused point,
/// no pieces pinned together at a point.
void CheckInvariants(const mgm::TearingMesh& mesh, double restVolume, double sign)
{
  EXPECT_NEAR(TotalVolume(mesh), restVolume, 1e-12 * std::fabs(restVolume));
  std::vector<char> used(mesh.NumberOfPoints(), 0);
  std::size_t inverted = 0;
  for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
  {
    if (!mesh.Alive[c])
      continue;
    const bool bad = !(sign * SignedVolume(mesh, c) > 1e-9);
    inverted += bad;
    if (bad)
      std::cout << "cell " << c << " of source " << mesh.SourceCell[c] << ": volume "
                << SignedVolume(mesh, c) << ", "
                << mesh.Cells.CellFaceOffsets[c + 1] - mesh.Cells.CellFaceOffsets[c] << " faces"
                << std::endl;
    for (std::int64_t v : mesh.Cells.CellPoints(c))
      used[v] = 1;
  }
  EXPECT_EQ(inverted, 0u) << "pieces inverted or of zero volume";
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "points used by no cell";
  EXPECT_EQ(PinnedPoints(mesh), 0u) << "cells touching at a point without a face between";
}

std::int64_t Fragments(const mgm::TearingMesh& mesh)
{
  std::vector<std::int64_t> labels, boundary;
  std::int64_t n = 0;
  mgm::FaceConnectivity(mesh, labels, n, boundary);
  return n;
}

bool HasParticle(const mgm::TearingMesh& mesh, std::int64_t v, std::int64_t p)
{
  const auto* ids = &mesh.Ids[v * mesh.Width];
  return std::find(ids, ids + mesh.Width, p) != ids + mesh.Width;
}

class Tear : public ::testing::TestWithParam<bool> // tetrahedra or hexahedra
{
};
} // namespace

TEST_P(Tear, BetweenPointsSplitsTheCellsAcrossAndCutsTheBeam)
{
  std::mt19937 rng(mgm::test::Seed(20261213));
  for (int trial = 0; trial < 8; ++trial)
  {
    // two particles at the beam's ends, a little off its axis: an oblique frontier
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    Scene s = MakeScene(7,
      3,
      3,
      GetParam(),
      { 0.0, 1.5 + u(rng), 1.5 + u(rng), 7.0 + u(rng), 1.5 + u(rng), 1.5 + u(rng) },
      rng,
      GetParam() && trial > 0 ? 0.2 : 0.0,
      0.0); // hexahedra keep planar faces
    mgm::TearingMesh mesh(s.Cells, s.Points.data(), s.Ids.data(), nullptr, s.Width, 2);
    const double volume = TotalVolume(mesh);
    const mgm::TearResult r = mesh.Tear(0, 1, s.Particles.data());
    ASSERT_EQ(r.Type, mgm::Frontier::Touching) << "trial " << trial;
    EXPECT_GT(r.SplitCells, 0u);
    EXPECT_GT(r.Inserted, 0u);
    CheckInvariants(mesh, volume, volume > 0 ? 1.0 : -1.0);
    EXPECT_EQ(Fragments(mesh), 2) << "trial " << trial;
    // a cut across the beam: every point of the cut is duplicated once
    EXPECT_EQ(r.Duplicated, r.FrontierPoints);
    // each side moves by its own particle only
    std::vector<std::int64_t> labels, boundary;
    std::int64_t n = 0;
    mgm::FaceConnectivity(mesh, labels, n, boundary);
    for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
    {
      if (!mesh.Alive[c])
        continue;
      for (std::int64_t v : mesh.Cells.CellPoints(c))
      {
        const std::int64_t other = HasParticle(mesh, v, 0) ? 1 : 0;
        EXPECT_FALSE(HasParticle(mesh, v, other)) << "point " << v << " on both sides";
      }
    }
  }
}

TEST_P(Tear, PointsThatLoseParticlesTakeTheirSidesNearestAgain)
{
  // two particles at each end of the beam, every point driven by its 2 nearest: the
  // points near the cut that had one of each side keep their side's one and take a
  // second of their side from their neighbours (the local re-flood of paper 4.3)
  std::mt19937 rng(mgm::test::Seed(20261220));
  Scene s = MakeScene(8,
    3,
    3,
    GetParam(),
    { 1.0, 0.5, 1.5, 1.0, 2.5, 1.5, 7.0, 0.5, 1.5, 7.0, 2.5, 1.5 },
    rng,
    GetParam() ? 0.2 : 0.0,
    0.0);
  for (std::size_t v = 0; v < s.Cells.NumberOfPoints; ++v)
  {
    std::vector<std::pair<double, std::int64_t>> d;
    for (std::int64_t p = 0; p < 4; ++p)
      d.emplace_back(mgm::Distance(&s.Points[3 * v], &s.Particles[3 * p]), p);
    std::sort(d.begin(), d.end());
    s.Ids[2 * v] = d[0].second;
    s.Ids[2 * v + 1] = d[1].second;
  }
  mgm::TearingMesh mesh(s.Cells, s.Points.data(), s.Ids.data(), nullptr, s.Width, 4);
  std::size_t mixedBefore = 0;
  for (std::size_t v = 0; v < s.Cells.NumberOfPoints; ++v)
    mixedBefore += (s.Ids[2 * v] < 2) != (s.Ids[2 * v + 1] < 2);
  ASSERT_GT(mixedBefore, 0u) << "points near the middle have one particle of each side";
  const mgm::TearResult r = mesh.Tear({ 0, 1 }, { 2, 3 }, s.Particles.data());
  ASSERT_GT(r.Duplicated, 0u);
  EXPECT_EQ(Fragments(mesh), 2);
  for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
  {
    if (!mesh.Alive[c])
      continue;
    for (std::int64_t v : mesh.Cells.CellPoints(c))
    {
      const std::int64_t* ids = &mesh.Ids[2 * v];
      ASSERT_GE(ids[0], 0) << "point " << v;
      EXPECT_GE(ids[1], 0) << "point " << v << " kept one particle only";
      EXPECT_EQ(ids[0] < 2, ids[1] < 2) << "point " << v << " has particles of both sides";
    }
  }
}

TEST_P(Tear, ThroughSharedPointsOnlyUnsews)
{
  mgm::test::Seed(0);
  std::mt19937 rng(0);
  // particles symmetric about x = 3: the points of that plane are shared (Figure 4.1)
  Scene s = MakeScene(6, 2, 2, GetParam(), { 0.0, 1.0, 1.0, 6.0, 1.0, 1.0 }, rng, 0.0, 1e-9);
  mgm::TearingMesh mesh(s.Cells, s.Points.data(), s.Ids.data(), nullptr, s.Width, 2);
  const double volume = TotalVolume(mesh);
  const mgm::TearResult r = mesh.Tear(0, 1, s.Particles.data());
  EXPECT_EQ(r.Type, mgm::Frontier::Shared);
  EXPECT_EQ(r.SplitCells, 0u);
  EXPECT_EQ(r.Inserted, 0u);
  EXPECT_EQ(r.FrontierPoints, 9u); // the 3 x 3 points of the plane
  EXPECT_EQ(r.Duplicated, 9u);
  CheckInvariants(mesh, volume, volume > 0 ? 1.0 : -1.0);
  EXPECT_EQ(Fragments(mesh), 2);
}

TEST_P(Tear, AnInnerFrontierLeavesAnInnerCrack)
{
  mgm::test::Seed(0);
  std::mt19937 rng(0);
  // a 3 x 3 x 3 lattice of particles; tear the centre from its +x neighbour only
  std::vector<double> particles;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        for (double c : { 1.5 + 3 * i + 0.1, 1.5 + 3 * j + 0.05, 1.5 + 3 * k + 0.02 })
          particles.push_back(c);
  Scene s = MakeScene(9, 9, 9, GetParam(), particles, rng, 0.0, 0.0);
  mgm::TearingMesh mesh(s.Cells, s.Points.data(), s.Ids.data(), nullptr, s.Width, 27);
  const double volume = TotalVolume(mesh);
  std::vector<std::int64_t> labels, boundary;
  std::int64_t n = 0;
  mgm::FaceConnectivity(mesh, labels, n, boundary);
  const std::size_t outer = boundary.size();
  const mgm::TearResult r = mesh.Tear(13, 14, s.Particles.data());
  EXPECT_NE(r.Type, mgm::Frontier::IllDefined);
  CheckInvariants(mesh, volume, volume > 0 ? 1.0 : -1.0);
  mgm::FaceConnectivity(mesh, labels, n, boundary);
  EXPECT_EQ(n, 1) << "an inner crack does not split the mesh";
  std::size_t crack = 0;
  for (std::int64_t f : boundary)
    crack += mesh.FaceCrack[f];
  EXPECT_GT(crack, 0u);
  EXPECT_GT(boundary.size(), outer) << "the crack faces bound the volume";
  EXPECT_LT(r.Duplicated, r.FrontierPoints) << "the crack's rim stays sewn";
}

TEST_P(Tear, IllDefinedFrontiersAreRemappedOrRefused)
{
  mgm::test::Seed(0);
  std::mt19937 rng(0);
  // overlapping areas (Figure 5.1): every point of the middle third has both particles
  Scene s = MakeScene(6, 2, 2, GetParam(), { 0.0, 1.0, 1.0, 6.0, 1.0, 1.0 }, rng, 0.0, 2.5);
  mgm::TearingMesh overlapping(s.Cells, s.Points.data(), s.Ids.data(), nullptr, s.Width, 2);
  const double volume = TotalVolume(overlapping);
  const mgm::TearResult r = overlapping.Tear(0, 1, s.Particles.data());
  EXPECT_EQ(r.Type, mgm::Frontier::Remapped);
  CheckInvariants(overlapping, volume, volume > 0 ? 1.0 : -1.0);
  EXPECT_EQ(Fragments(overlapping), 2);
  // disjoint and not touching (Figure 5.2): a third particle's area lies between; the
  // two areas grow through it until they meet, and the cut goes through its middle
  Scene t =
    MakeScene(6, 2, 2, GetParam(), { 0.0, 1.0, 1.0, 6.0, 1.0, 1.0, 3.0, 1.0, 1.0 }, rng, 0.0, 0.0);
  mgm::TearingMesh apart(t.Cells, t.Points.data(), t.Ids.data(), nullptr, t.Width, 3);
  const mgm::TearResult grown = apart.Tear(0, 1, t.Particles.data());
  EXPECT_EQ(grown.Type, mgm::Frontier::Remapped);
  CheckInvariants(apart, volume, volume > 0 ? 1.0 : -1.0);
  EXPECT_EQ(Fragments(apart), 2);
  for (std::size_t v = 0; v < apart.NumberOfPoints(); ++v) // the cut at x = 3
    EXPECT_FALSE(HasParticle(apart, v, 0) && apart.Rest[3 * v] > 3.0 + 1e-9) << "point " << v;
  // a particle that drives no point
  EXPECT_EQ(apart.Tear(0, 0, t.Particles.data()).Type, mgm::Frontier::NoCells);
  // areas with no path between them (a mesh in two boxes a cube apart): refused,
  // nothing changes
  Scene u = MakeScene(2, 2, 2, GetParam(), { 1.0, 1.0, 1.0 }, rng, 0.0, 0.0);
  const std::size_t n = u.Cells.NumberOfPoints;
  mgm::VolumeCells boxes = u.Cells;
  boxes.NumberOfPoints = 2 * n;
  for (std::size_t c = 0; c < u.Cells.NumberOfCells(); ++c)
    boxes.CellFaceOffsets.push_back(
      u.Cells.CellFaceOffsets[c + 1] + u.Cells.CellFaceOffsets.back());
  for (std::size_t f = 1; f < u.Cells.FaceOffsets.size(); ++f)
    boxes.FaceOffsets.push_back(
      u.Cells.FaceOffsets[f] + static_cast<std::int64_t>(u.Cells.FacePoints.size()));
  for (std::int64_t id : u.Cells.FacePoints)
    boxes.FacePoints.push_back(id + static_cast<std::int64_t>(n));
  std::vector<double> points = u.Points;
  std::vector<std::int64_t> ids;
  for (std::size_t v = 0; v < 2 * n; ++v)
  {
    if (v >= n)
      points.insert(points.end(),
        { u.Points[3 * (v - n)] + 3.0, u.Points[3 * (v - n) + 1], u.Points[3 * (v - n) + 2] });
    ids.insert(ids.end(), { v < n ? 0 : 1, -1 });
  }
  mgm::TearingMesh separate(boxes, points.data(), ids.data(), nullptr, 2, 2);
  const double particles[] = { 1.0, 1.0, 1.0, 4.0, 1.0, 1.0 };
  EXPECT_EQ(separate.Tear(0, 1, particles).Type, mgm::Frontier::IllDefined);
  EXPECT_EQ(separate.NumberOfPoints(), 2 * n);
  EXPECT_EQ(Fragments(separate), 2);
}

TEST_P(Tear, TheSameTearsGiveTheSameMesh)
{
  const std::uint32_t seed = mgm::test::Seed(7);
  auto run = [&]()
  {
    std::mt19937 rng(seed);
    const auto particles = mgm::test::RandomPoints(12, rng, 0.5, 5.5);
    Scene s = MakeScene(6, 6, 6, GetParam(), particles, rng, GetParam() ? 0.2 : 0.0, 0.0);
    mgm::TearingMesh mesh(s.Cells, s.Points.data(), s.Ids.data(), nullptr, s.Width, 12);
    const double volume = TotalVolume(mesh);
    for (const auto& pair : mgm::NeighbourPairs(mesh, s.Particles.data()))
      if ((pair.A + pair.B) % 3 == 0)
        mesh.Tear(pair.A, pair.B, s.Particles.data());
    CheckInvariants(mesh, volume, volume > 0 ? 1.0 : -1.0);
    return mesh;
  };
  const mgm::TearingMesh a = run(), b = run();
  EXPECT_GT(a.NumberOfPoints(), 343u);
  EXPECT_EQ(a.Cells.FacePoints, b.Cells.FacePoints);
  EXPECT_EQ(a.Rest, b.Rest);
  EXPECT_EQ(a.Ids, b.Ids);
}

INSTANTIATE_TEST_SUITE_P(HexahedraAndTetrahedra,
  Tear,
  ::testing::Values(false, true),
  [](const ::testing::TestParamInfo<bool>& info)
  { return info.param ? "Tetrahedra" : "Hexahedra"; });

TEST(TearEvents, ElongationCompressionAndOrder)
{
  const std::vector<mgm::ParticlePair> pairs{ { 0, 1, 1.0 }, { 1, 2, 1.0 }, { 0, 2, 0.0 } };
  const double current[] = { 0, 0, 0, 3, 0, 0, 3, 0, 0 }; // 0-1 stretched 3x, 1-2 crushed to 0
  std::vector<mgm::TearEvent> events;
  std::size_t skipped = 0;
  mgm::ParticleEvents(pairs, current, 2.0, 0.5, events, skipped);
  mgm::SortEvents(events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(skipped, 1u);
  EXPECT_EQ(events[0].Kind, mgm::EventKind::ParticleCompression); // zero length: the worst
  EXPECT_EQ(events[0].Ratio, 0.0);
  EXPECT_EQ(events[1].Kind, mgm::EventKind::ParticleElongation);
  EXPECT_DOUBLE_EQ(events[1].Ratio, 3.0);
}

TEST(CellSplit, ACutOnlyMeetsAFaceAlongAChord)
{
  // a cube, its top face (z = 1) on P_j's side, point 2 of the bottom on P_i's and the
  // other three bottom points on the frontier: a plane through them would hold the whole
  // bottom, so a cut through them overlaps the bottom face; refused (the tear then moves
  // the frontier onto the points instead)
  const mgm::VolumeCells cube = mgm::test::Box(1, 1, 1, false);
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> inserted; // one per edge
  auto crossing = [&](std::int64_t a, std::int64_t b)
  { return inserted.emplace(std::make_pair(a, b), 100 + inserted.size()).first->second; };
  mgm::CellPieces pieces;
  auto overlapping = [](std::int64_t v) { return v >= 4 ? 1 : v == 2 ? -1 : 0; };
  EXPECT_FALSE(mgm::SplitCell(cube, 0, overlapping, crossing, pieces));
  EXPECT_TRUE(pieces.Negative.empty() && pieces.Positive.empty());
  // the same cube cut between its bottom and top: two pieces, the cut meets every side
  // face in one chord
  auto across = [](std::int64_t v) { return v >= 4 ? 1 : -1; };
  ASSERT_TRUE(mgm::SplitCell(cube, 0, across, crossing, pieces));
  EXPECT_EQ(pieces.Negative.size(), 5u + 2u); // bottom, 4 halves of the sides, 2 triangles
  EXPECT_EQ(pieces.Positive.size(), 5u + 2u);
}

TEST(IndexMap, AgreesWithAStandardMap)
{
  std::mt19937 rng(mgm::test::Seed(31));
  std::uniform_int_distribution<std::int64_t> key(0, 200);
  std::uniform_int_distribution<int> bit(0, 3);
  std::vector<mgm::IndexMap::Entry> pairs;
  std::map<std::int64_t, int> reference;
  for (int k = 0; k < 300; ++k)
  {
    const std::int64_t v = key(rng);
    const int b = 1 << bit(rng);
    pairs.emplace_back(v, b);
    reference[v] |= b;
  }
  std::vector<int> table(150, mgm::IndexMap::Absent); // grown on demand
  {
    mgm::IndexMap map(table);
    map.Merge(mgm::OrById(pairs));
    for (int k = 0; k < 300; ++k) // changes, new ids in the middle and past the end
    {
      const std::int64_t v = key(rng) + (k % 3 == 0 ? 200 : 0);
      map.Set(v, reference[v] = bit(rng) - 1);
    }
    std::vector<mgm::IndexMap::Entry> ring; // ids not in the map yet, merged in one pass
    for (std::int64_t v = 0; v < 600; v += 7)
    {
      if (!reference.count(v))
      {
        ring.emplace_back(v, reference[v] = 2);
      }
    }
    map.Merge(ring);
    std::vector<mgm::IndexMap::Entry> entries;
    for (std::int64_t v : map.Keys())
      entries.emplace_back(v, map.Get(v));
    EXPECT_EQ(entries, std::vector<mgm::IndexMap::Entry>(reference.begin(), reference.end()));
    for (std::int64_t v = -1; v < 700; ++v)
    {
      EXPECT_EQ(map.Get(v), reference.count(v) ? reference[v] : 0) << "point " << v;
      EXPECT_EQ(map.Has(v), reference.count(v) > 0) << "point " << v;
    }
  }
  // gone: the table is as it was, for the next tear
  EXPECT_EQ(std::count(table.begin(), table.end(), mgm::IndexMap::Absent),
    static_cast<std::ptrdiff_t>(table.size()));
}
