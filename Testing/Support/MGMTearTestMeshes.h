// SPDX-License-Identifier: GPL-3.0-or-later
// Tearing meshes for the core tests of the tear: seeded boxes with their particles.
#ifndef MGMTearTestMeshes_h
#define MGMTearTestMeshes_h

#include "MGMGeometry.h"
#include "MGMTear.h"
#include "MGMTearRegion.h"
#include "MGMTestUtilities.h"

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

namespace mgm
{
namespace test
{
/// A box of hexahedra or tetrahedra, its points jittered, each with its nearest particle
/// and, within `tie`, the next one.
inline mgm::TearingMesh TearingBox(int nx,
  int ny,
  int nz,
  bool tetrahedra,
  const std::vector<double>& particles,
  std::mt19937& rng,
  double jitter,
  double tie)
{
  const mgm::VolumeCells cells = mgm::test::Box(nx, ny, nz, tetrahedra);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<double> points;
  std::vector<std::int64_t> ids;
  std::vector<double> weights;
  const std::size_t np = particles.size() / 3;
  for (std::size_t id = 0; id < cells.NumberOfPoints; ++id)
  {
    const int g[3] = { static_cast<int>(id % (nx + 1)),
      static_cast<int>((id / (nx + 1)) % (ny + 1)),
      static_cast<int>(id / ((nx + 1) * (ny + 1))) };
    const int n[3] = { nx, ny, nz };
    for (int k = 0; k < 3; ++k)
    {
      points.push_back(g[k] + (g[k] > 0 && g[k] < n[k] ? u(rng) : 0.0));
    }
    std::vector<std::pair<double, std::int64_t>> d;
    for (std::size_t p = 0; p < np; ++p)
    {
      d.emplace_back(mgm::Distance(&points[3 * id], &particles[3 * p]), p);
    }
    std::sort(d.begin(), d.end());
    const bool second = np > 1 && d[1].first - d[0].first < tie;
    ids.insert(ids.end(), { d[0].second, second ? d[1].second : -1 });
    weights.insert(weights.end(), { d[0].first, second ? d[1].first : 0.0 });
  }
  return mgm::TearingMesh(cells, points.data(), ids.data(), weights.data(), 2, np);
}

/// A piece of a tearing mesh, numbered in the whole mesh.
struct TearingPiece
{
  std::unique_ptr<mgm::TearingMesh> Mesh;
  mgm::TearPieceNumbering Numbering;
};

/**
 * Piece r of `whole`: its live cells that `owner` gives r, with their points and all they
 * carry (particles, sources, cracks, edges), numbered in the whole mesh's order or, with
 * `shuffle`, in a seeded random order (a piece's numbering need not follow the whole's).
 */
inline TearingPiece PieceOfMesh(const mgm::TearingMesh& whole,
  const std::vector<int>& owner,
  int r,
  std::mt19937* shuffle = nullptr)
{
  TearingPiece piece;
  std::vector<std::int64_t>& wholeCell = piece.Numbering.WholeCell;
  std::vector<std::int64_t>& wholePoint = piece.Numbering.WholePoint;
  for (std::size_t c = 0; c < whole.Cells.NumberOfCells(); ++c)
    if (owner[c] == r && whole.Alive[c])
      wholeCell.push_back(static_cast<std::int64_t>(c));
  for (std::int64_t c : wholeCell)
    for (std::int64_t v : whole.Cells.CellPoints(static_cast<std::size_t>(c)))
      wholePoint.push_back(v);
  std::sort(wholePoint.begin(), wholePoint.end());
  wholePoint.erase(std::unique(wholePoint.begin(), wholePoint.end()), wholePoint.end());
  if (shuffle)
    std::shuffle(wholePoint.begin(), wholePoint.end(), *shuffle);
  std::vector<std::int64_t> local(whole.NumberOfPoints(), -1);
  for (std::size_t k = 0; k < wholePoint.size(); ++k)
    local[wholePoint[k]] = static_cast<std::int64_t>(k);
  mgm::VolumeCells cells;
  cells.NumberOfPoints = wholePoint.size();
  std::vector<char> crack;
  for (std::int64_t c : wholeCell)
  {
    for (std::int64_t f = whole.Cells.CellFaceOffsets[c]; f < whole.Cells.CellFaceOffsets[c + 1];
         ++f)
    {
      for (std::int64_t i = whole.Cells.FaceOffsets[f]; i < whole.Cells.FaceOffsets[f + 1]; ++i)
        cells.FacePoints.push_back(local[whole.Cells.FacePoints[i]]);
      cells.FaceOffsets.push_back(static_cast<std::int64_t>(cells.FacePoints.size()));
      crack.push_back(whole.FaceCrack[f]);
    }
    cells.CellFaceOffsets.push_back(static_cast<std::int64_t>(cells.FaceOffsets.size() - 1));
  }
  const auto w = static_cast<std::size_t>(whole.Width);
  std::vector<double> rest, weights;
  std::vector<std::int64_t> ids;
  for (std::int64_t v : wholePoint)
  {
    rest.insert(rest.end(), &whole.Rest[3 * v], &whole.Rest[3 * v] + 3);
    ids.insert(ids.end(), &whole.Ids[w * v], &whole.Ids[w * v] + w);
    weights.insert(weights.end(), &whole.Weights[w * v], &whole.Weights[w * v] + w);
  }
  piece.Mesh.reset(new mgm::TearingMesh(
    cells, rest.data(), ids.data(), weights.data(), whole.Width, whole.NumberOfParticles()));
  mgm::TearingMesh& mesh = *piece.Mesh;
  for (std::size_t k = 0; k < wholePoint.size(); ++k)
  {
    mesh.SourcePoint[k] = whole.SourcePoint[wholePoint[k]];
    mesh.DataPoint[k] = whole.DataPoint[wholePoint[k]];
    mesh.Changed[k] = whole.Changed[wholePoint[k]];
    const auto inserted = whole.Inserted.find(wholePoint[k]);
    if (inserted != whole.Inserted.end())
      mesh.Inserted[static_cast<std::int64_t>(k)] = inserted->second;
  }
  mesh.FaceCrack = crack;
  for (std::size_t k = 0; k < wholeCell.size(); ++k)
    mesh.SourceCell[k] = whole.SourceCell[wholeCell[k]];
  piece.Numbering.WholePoints = static_cast<std::int64_t>(whole.NumberOfPoints());
  piece.Numbering.WholeCells = static_cast<std::int64_t>(whole.Cells.NumberOfCells());
  piece.Numbering.OwnSourceCells = mesh.SourceCell;
  std::sort(piece.Numbering.OwnSourceCells.begin(), piece.Numbering.OwnSourceCells.end());
  piece.Numbering.Index();
  return piece;
}
} // namespace test
} // namespace mgm

#endif
