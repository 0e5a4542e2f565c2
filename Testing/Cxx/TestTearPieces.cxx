// SPDX-License-Identifier: GPL-3.0-or-later
// The tear of a mesh split into pieces (MGMTearPieces.h), each piece on a thread of its
// own that talks to the others only through all-gathers: after every tear of a sequence,
// the pieces together hold exactly the whole mesh's live cells (each once, by its owner),
// with the whole mesh's faces, points and particles; the new points sit where the whole
// mesh's timeline puts them; the fragments are the whole mesh's, numbered alike.
#include "MGMTearPieces.h"
#include "MGMTearTestMeshes.h"
#include "MGMTearTimeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <random>
#include <thread>
#include <tuple>

namespace
{
/// All-gathers between threads: each deposits its values, waits for the others, reads all.
class ThreadExchange
{
public:
  explicit ThreadExchange(int n)
    : Ints(n)
    , Reals(n)
    , Size(n)
  {
  }
  template<typename T>
  std::vector<T> Gather(int rank, const std::vector<T>& mine, std::vector<std::vector<T>>& slots)
  {
    slots[rank] = mine;
    this->Wait();
    std::vector<T> all;
    for (const auto& s : slots)
      all.insert(all.end(), s.begin(), s.end());
    this->Wait(); // nobody writes again before everybody read
    return all;
  }
  std::vector<std::vector<std::int64_t>> Ints;
  std::vector<std::vector<double>> Reals;

private:
  void Wait()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const long generation = this->Generation;
    if (++this->Arrived == this->Size)
    {
      this->Arrived = 0;
      ++this->Generation;
      this->Condition.notify_all();
      return;
    }
    this->Condition.wait(lock, [&] { return this->Generation != generation; });
  }
  int Size, Arrived = 0;
  long Generation = 0;
  std::mutex Mutex;
  std::condition_variable Condition;
};

class ThreadPiece : public mgm::TearExchange
{
public:
  ThreadPiece(ThreadExchange& exchange, int rank)
    : Shared(exchange)
    , Rank(rank)
  {
  }
  std::vector<std::int64_t> AllGather(const std::vector<std::int64_t>& mine) override
  {
    return this->Shared.Gather(this->Rank, mine, this->Shared.Ints);
  }
  std::vector<double> AllGather(const std::vector<double>& mine) override
  {
    return this->Shared.Gather(this->Rank, mine, this->Shared.Reals);
  }

private:
  ThreadExchange& Shared;
  int Rank;
};

/// A piece on its thread: its mesh and numbering, and its points' positions.
struct Piece : mgm::test::TearingPiece
{
  std::vector<double> Positions;
};

Piece MakePiece(const mgm::TearingMesh& whole,
  const std::vector<int>& owner,
  int r,
  const std::vector<double>& positions,
  std::mt19937& rng)
{
  Piece piece;
  static_cast<mgm::test::TearingPiece&>(piece) = mgm::test::PieceOfMesh(whole, owner, r, &rng);
  for (std::int64_t v : piece.Numbering.WholePoint)
    piece.Positions.insert(piece.Positions.end(), &positions[3 * v], &positions[3 * v] + 3);
  return piece;
}

/// The pieces hold the whole mesh's live cells, each once, as the whole mesh has them.
void ExpectPiecesAreTheMesh(const std::vector<Piece>& pieces,
  const mgm::TearingMesh& whole,
  const std::vector<double>& positions,
  const std::string& when)
{
  SCOPED_TRACE(when);
  std::vector<int> held(whole.Cells.NumberOfCells(), 0);
  std::size_t wrongFaces = 0, wrongPoints = 0;
  for (const Piece& piece : pieces)
  {
    const mgm::TearingMesh& mesh = *piece.Mesh;
    const auto& number = piece.Numbering;
    ASSERT_EQ(number.WholePoints, static_cast<std::int64_t>(whole.NumberOfPoints()));
    ASSERT_EQ(number.WholeCells, static_cast<std::int64_t>(whole.Cells.NumberOfCells()));
    for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
    {
      if (!mesh.Alive[c])
        continue;
      const std::int64_t w = number.WholeCell[c];
      ++held[w];
      std::vector<std::int64_t> a, b;
      for (std::int64_t i = mesh.Cells.FaceOffsets[mesh.Cells.CellFaceOffsets[c]];
           i < mesh.Cells.FaceOffsets[mesh.Cells.CellFaceOffsets[c + 1]];
           ++i)
        a.push_back(number.WholePoint[mesh.Cells.FacePoints[i]]);
      for (std::int64_t i = whole.Cells.FaceOffsets[whole.Cells.CellFaceOffsets[w]];
           i < whole.Cells.FaceOffsets[whole.Cells.CellFaceOffsets[w + 1]];
           ++i)
        b.push_back(whole.Cells.FacePoints[i]);
      wrongFaces += a != b || mesh.SourceCell[c] != whole.SourceCell[w];
    }
    for (std::size_t v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      const std::int64_t w = number.WholePoint[v];
      bool same = mesh.SourcePoint[v] == whole.SourcePoint[w] &&
                  mesh.DataPoint[v] == whole.DataPoint[w] && mesh.Changed[v] == whole.Changed[w];
      for (int k = 0; k < 3; ++k)
        same = same && mesh.Rest[3 * v + k] == whole.Rest[3 * w + k] &&
               piece.Positions[3 * v + k] == positions[3 * w + k];
      for (int k = 0; k < 2; ++k)
        same = same && mesh.Ids[2 * v + k] == whole.Ids[2 * w + k] &&
               mesh.Weights[2 * v + k] == whole.Weights[2 * w + k];
      wrongPoints += !same;
    }
  }
  std::size_t wrongCells = 0;
  for (std::size_t c = 0; c < held.size(); ++c)
    wrongCells += held[c] != (whole.Alive[c] ? 1 : 0);
  EXPECT_EQ(wrongCells, 0u) << "live cells not held once";
  EXPECT_EQ(wrongFaces, 0u) << "cells whose faces differ";
  EXPECT_EQ(wrongPoints, 0u) << "points whose data or position differ";
}

/// (tetrahedra or hexahedra, the distance within which a point takes a second particle)
class TearPieces : public ::testing::TestWithParam<std::tuple<bool, double>>
{
};
} // namespace

TEST_P(TearPieces, PiecesTornTogetherAreTheWholeMeshTorn)
{
  const std::uint32_t seed = mgm::test::Seed(23);
  std::mt19937 rng(seed);
  const std::size_t np = 30;
  const auto particles = mgm::test::RandomPoints(np, rng, 0.5, 9.5);
  const bool tetrahedra = std::get<0>(GetParam());
  mgm::TearingMesh whole = mgm::test::TearingBox(
    10, 10, 10, tetrahedra, particles, rng, tetrahedra ? 0.2 : 0.0, std::get<1>(GetParam()));
  std::vector<double> positions = whole.Rest;
  std::uniform_real_distribution<double> shake(-0.05, 0.05);
  for (double& x : positions)
    x += shake(rng);
  // three pieces: slabs along x with a seeded ragged border
  const int n = 3;
  std::vector<int> owner(whole.Cells.NumberOfCells());
  std::uniform_real_distribution<double> ragged(-1.0, 1.0);
  for (std::size_t c = 0; c < owner.size(); ++c)
  {
    const double x = whole.Rest[3 * whole.Cells.CellPoints(c)[0]] + ragged(rng);
    owner[c] = std::max(0, std::min(n - 1, static_cast<int>(x / 10.0 * n)));
  }
  std::vector<Piece> pieces;
  for (int r = 0; r < n; ++r)
    pieces.push_back(MakePiece(whole, owner, r, positions, rng));
  std::vector<std::pair<std::vector<std::int64_t>, std::vector<std::int64_t>>> tears;
  for (const auto& pair : mgm::NeighbourPairs(whole, particles.data()))
    if ((pair.A * 5 + pair.B) % 7 == 0)
      tears.push_back({ { pair.A }, { pair.B } });
  tears.push_back({ { 0, 1, 2 }, { 3, 4 } });
  // and a cut across the whole mesh: the particles left of the middle against the others
  std::vector<std::int64_t> left, right;
  for (std::size_t p = 0; p < np; ++p)
    (particles[3 * p] < 5.0 ? left : right).push_back(static_cast<std::int64_t>(p));
  tears.push_back({ left, right });
  ASSERT_GT(tears.size(), 4u);
  ExpectPiecesAreTheMesh(pieces, whole, positions, "before the tears");
  ThreadExchange shared(n);
  // the tears in steps of three (a step's tears share one region on the pieces)
  for (std::size_t first = 0; first < tears.size(); first += 3)
  {
    std::vector<mgm::TearPlan> plans;
    std::vector<mgm::TearResult> expected;
    for (std::size_t t = first; t < std::min(first + 3, tears.size()); ++t)
    {
      mgm::TearPlan plan;
      plan.GroupI = tears[t].first;
      plan.GroupJ = tears[t].second;
      plans.push_back(plan);
      expected.push_back(whole.Tear(plan.GroupI, plan.GroupJ, particles.data()));
      mgm::PlaceTornPoints(whole, expected.back(), positions);
    }
    std::vector<std::vector<mgm::TearResult>> results(n);
    std::vector<std::string> errors(n);
    std::vector<std::thread> threads;
    for (int r = 0; r < n; ++r)
      threads.emplace_back(
        [&, r]()
        {
          ThreadPiece exchange(shared, r);
          try
          {
            results[r] =
              mgm::TearPieceByRegions({ pieces[r].Mesh.get(), &pieces[r].Numbering, &exchange },
                plans,
                particles.data(),
                pieces[r].Positions);
          }
          catch (const std::exception& e)
          {
            errors[r] = e.what();
          }
        });
    for (auto& thread : threads)
      thread.join();
    for (int r = 0; r < n; ++r)
    {
      ASSERT_EQ(errors[r], "") << "piece " << r;
      ASSERT_EQ(results[r].size(), expected.size());
      for (std::size_t k = 0; k < expected.size(); ++k)
      {
        EXPECT_EQ(results[r][k].Type, expected[k].Type);
        EXPECT_EQ(results[r][k].SourceCells, expected[k].SourceCells);
        EXPECT_EQ(results[r][k].ChangedPoints, expected[k].ChangedPoints);
        EXPECT_EQ(results[r][k].Copies, expected[k].Copies);
        EXPECT_EQ(results[r][k].SplitCells, expected[k].SplitCells);
      }
    }
    ExpectPiecesAreTheMesh(pieces, whole, positions, "after tear " + std::to_string(first + 2));
  }
  // the fragments and the surfaces' faces
  std::vector<std::int64_t> labels, boundary;
  std::int64_t fragments = 0;
  mgm::FaceConnectivity(whole, labels, fragments, boundary);
  std::vector<std::vector<std::int64_t>> pieceLabels(n), pieceBoundary(n);
  std::vector<std::int64_t> pieceFragments(n);
  std::vector<std::thread> threads;
  for (int r = 0; r < n; ++r)
    threads.emplace_back(
      [&, r]()
      {
        ThreadPiece exchange(shared, r);
        mgm::PieceFaceConnectivity(*pieces[r].Mesh,
          pieces[r].Numbering,
          exchange,
          pieceLabels[r],
          pieceFragments[r],
          pieceBoundary[r]);
      });
  for (auto& thread : threads)
    thread.join();
  std::size_t faces = 0, wrong = 0;
  for (int r = 0; r < n; ++r)
  {
    EXPECT_EQ(pieceFragments[r], fragments);
    faces += pieceBoundary[r].size();
    for (std::size_t c = 0; c < pieceLabels[r].size(); ++c)
      if (pieces[r].Mesh->Alive[c])
        wrong += pieceLabels[r][c] != labels[pieces[r].Numbering.WholeCell[c]];
  }
  EXPECT_EQ(wrong, 0u) << "cells in another fragment than the whole mesh's";
  EXPECT_EQ(faces, boundary.size()) << "the surfaces' faces";
  std::cout << tears.size() << " tears, " << whole.NumberOfPoints() << " points, " << fragments
            << " fragments" << std::endl;
  // (with shared points the areas overlap, and a hexahedral cut leaves its rim whole: the
  // cut across is partial)
  if (std::get<0>(GetParam()) && std::get<1>(GetParam()) == 0.0)
    EXPECT_GT(fragments, 1) << "the cut across the middle separates the mesh";
}

INSTANTIATE_TEST_SUITE_P(HexahedraAndTetrahedra,
  TearPieces,
  ::testing::Combine(::testing::Values(false, true), ::testing::Values(0.0, 0.3)),
  [](const ::testing::TestParamInfo<std::tuple<bool, double>>& info)
  {
    return std::string(std::get<0>(info.param) ? "Tetrahedra" : "Hexahedra") +
           (std::get<1>(info.param) > 0 ? "WithSharedPoints" : "");
  });
