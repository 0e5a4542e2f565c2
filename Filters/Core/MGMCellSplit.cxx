// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMCellSplit.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace mgm
{
namespace
{
using Polygon = std::vector<std::int64_t>;

/// Split a face; `negative` / `positive` get the parts (empty when none). False when the
/// face has no clear chord.
bool SplitFace(const Polygon& face,
  const std::function<int(std::int64_t)>& side,
  const std::function<std::int64_t(std::int64_t, std::int64_t)>& crossing,
  Polygon& negative,
  Polygon& positive)
{
  negative.clear();
  positive.clear();
  // the face with its cut points, and their sides (kept from face to face: no allocation)
  thread_local Polygon points;
  thread_local std::vector<int> sides;
  thread_local std::vector<std::size_t> nonzero;
  points.clear();
  sides.clear();
  nonzero.clear();
  const std::size_t n = face.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::int64_t a = face[k], b = face[(k + 1) % n];
    const int sa = side(a), sb = side(b);
    points.push_back(a);
    sides.push_back(sa);
    if (sa * sb == -1)
    {
      points.push_back(sa < 0 ? crossing(a, b) : crossing(b, a));
      sides.push_back(0);
    }
  }
  const bool hasNegative = std::count(sides.begin(), sides.end(), -1) > 0;
  const bool hasPositive = std::count(sides.begin(), sides.end(), 1) > 0;
  if (!hasNegative && !hasPositive)
  {
    return false;
  }
  if (!hasNegative || !hasPositive)
  {
    (hasNegative ? negative : positive) = points;
    return true;
  }
  // the chords' ends: the single 0 between a run of one side and a run of the other
  const std::size_t m = points.size();
  for (std::size_t k = 0; k < m; ++k)
  {
    if (sides[k] != 0)
    {
      nonzero.push_back(k);
    }
  }
  std::size_t toPositive = m, toNegative = m;
  for (std::size_t q = 0; q < nonzero.size(); ++q)
  {
    const std::size_t from = nonzero[q], to = nonzero[(q + 1) % nonzero.size()];
    if (sides[from] == sides[to])
    {
      continue;
    }
    const std::size_t gap = (to + m - from) % m - 1;
    std::size_t& end = sides[from] < 0 ? toPositive : toNegative;
    if (gap != 1 || end != m)
    {
      return false;
    }
    end = (from + 1) % m;
  }
  for (std::size_t k = toNegative;; k = (k + 1) % m)
  {
    negative.push_back(points[k]);
    if (k == toPositive)
    {
      break;
    }
  }
  for (std::size_t k = toPositive;; k = (k + 1) % m)
  {
    positive.push_back(points[k]);
    if (k == toNegative)
    {
      break;
    }
  }
  return true;
}

/// The loop of the edges of `faces` that no other face of them runs back along, into
/// `loop`; empty when they do not make exactly one simple loop.
void OpenBoundary(const std::vector<Polygon>& faces, Polygon& loop)
{
  // kept from cell to cell: no allocation
  thread_local std::vector<std::pair<std::int64_t, std::int64_t>> edges, open;
  edges.clear();
  open.clear();
  loop.clear();
  for (const Polygon& f : faces)
  {
    for (std::size_t k = 0; k < f.size(); ++k)
    {
      edges.emplace_back(f[k], f[(k + 1) % f.size()]);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (const auto& e : edges)
  {
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first)))
    {
      open.push_back(e);
    }
  }
  if (open.size() < 3)
  {
    return;
  }
  for (std::size_t k = 1; k < open.size(); ++k)
  {
    if (open[k].first == open[k - 1].first)
    {
      return; // two loops through one point
    }
  }
  loop.push_back(open.front().first);
  std::int64_t at = open.front().second;
  while (at != loop.front() && loop.size() <= open.size())
  {
    loop.push_back(at);
    const auto next = std::lower_bound(
      open.begin(), open.end(), std::make_pair(at, std::numeric_limits<std::int64_t>::min()));
    if (next == open.end() || next->first != at)
    {
      loop.clear();
      return;
    }
    at = next->second;
  }
  if (loop.size() != open.size())
  {
    loop.clear(); // more than one loop
    return;
  }
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
}
/// A plane meets a face that is not in it along a chord: two points at most. Three
/// points of the loop on one face (0 points there made so by a tolerance) would make the
/// cut overlap the face, a piece with two faces in one place.
bool LoopMeetsFacesInChords(const VolumeCells& cells, std::int64_t c, const Polygon& cut)
{
  thread_local Polygon loop;
  loop.assign(cut.begin(), cut.end());
  std::sort(loop.begin(), loop.end());
  for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
  {
    const auto count = std::count_if(cells.FacePoints.begin() + cells.FaceOffsets[f],
      cells.FacePoints.begin() + cells.FaceOffsets[f + 1],
      [&](std::int64_t v) { return std::binary_search(loop.begin(), loop.end(), v); });
    if (count > 2)
    {
      return false;
    }
  }
  return true;
}
} // namespace

bool SplitCell(const VolumeCells& cells,
  std::int64_t c,
  const std::function<int(std::int64_t)>& side,
  const std::function<std::int64_t(std::int64_t, std::int64_t)>& crossing,
  CellPieces& pieces)
{
  pieces = CellPieces();
  thread_local Polygon negative, positive, face, loop, back, positiveLoop;
  const std::int64_t first = cells.CellFaceOffsets[c];
  const auto faces = static_cast<std::size_t>(cells.CellFaceOffsets[c + 1] - first);
  for (auto* piece : { &pieces.Negative, &pieces.Positive })
  {
    piece->reserve(faces + 4); // its faces' parts and the cut's triangles
  }
  for (auto* parents : { &pieces.NegativeParent, &pieces.PositiveParent })
  {
    parents->reserve(faces + 4);
  }
  for (std::int64_t f = first; f < cells.CellFaceOffsets[c + 1]; ++f)
  {
    face.assign(cells.FacePoints.begin() + cells.FaceOffsets[f],
      cells.FacePoints.begin() + cells.FaceOffsets[f + 1]);
    if (!SplitFace(face, side, crossing, negative, positive))
    {
      pieces = CellPieces();
      return false;
    }
    if (!negative.empty())
    {
      pieces.Negative.push_back(negative);
      pieces.NegativeParent.push_back(static_cast<int>(f - first));
    }
    if (!positive.empty())
    {
      pieces.Positive.push_back(positive);
      pieces.PositiveParent.push_back(static_cast<int>(f - first));
    }
  }
  // the negative piece runs the cut loop backwards, the positive one forwards
  OpenBoundary(pieces.Negative, loop);
  back.clear();
  if (!loop.empty())
  {
    back.push_back(loop.front());
    back.insert(back.end(), loop.rbegin(), loop.rend() - 1);
  }
  if (!loop.empty() && !pieces.Positive.empty())
  {
    OpenBoundary(pieces.Positive, positiveLoop);
  }
  if (loop.empty() || pieces.Positive.empty() || positiveLoop != back ||
      !LoopMeetsFacesInChords(cells, c, loop))
  {
    pieces = CellPieces();
    return false;
  }
  // the cut, fanned into triangles from its smallest point: the same surface for both
  // pieces (and for any reader) even where the cut points are not coplanar
  for (std::size_t k = 1; k + 1 < loop.size(); ++k)
  {
    pieces.Negative.push_back({ loop[0], loop[k + 1], loop[k] });
    pieces.NegativeParent.push_back(-1);
    pieces.Positive.push_back({ loop[0], loop[k], loop[k + 1] });
    pieces.PositiveParent.push_back(-1);
  }
  return true;
}
} // namespace mgm
