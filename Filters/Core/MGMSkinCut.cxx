// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMSkinCut.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <list>
#include <map>
#include <unordered_map>
#include <utility>

namespace mgm
{
namespace
{
/// Bisections of an edge: 2^-30 of its length (about 1e-9).
constexpr int Bisections = 30;
/// Where an edge's end is classified: this far along the edge (in edge lengths), so that a
/// skin point on a crack face takes the side of the edge, the same for both its polygons.
constexpr double Nudge = 1e-6;

class Cutter
{
public:
  Cutter(const double* rest,
    std::size_t numberOfPoints,
    const std::vector<std::int64_t>& fragment,
    const std::function<std::int64_t(const double*)>& fragmentAt,
    SkinCut& cut)
    : Rest(rest)
    , NumberOfPoints(numberOfPoints)
    , Fragment(fragment)
    , FragmentAt(fragmentAt)
    , Cut(cut)
  {
  }

  /// What the edge (a, b) is: the fragment at each end (seen from inside the edge) and,
  /// when they differ, the crossing: the new point on a's side and the one on b's side
  /// ((-1, -1) where a third fragment lies between).
  struct Edge
  {
    std::int64_t FromA, FromB;
    std::int64_t PointA = -1, PointB = -1;
  };

  Edge Classify(std::int64_t a, std::int64_t b)
  {
    const std::int64_t u = std::min(a, b), w = std::max(a, b);
    auto found = this->Known.find({ u, w });
    if (found == this->Known.end())
    {
      found = this->Known.emplace(std::make_pair(u, w), this->Bisect(u, w)).first;
    }
    Edge e = found->second;
    if (a != u)
    {
      std::swap(e.FromA, e.FromB);
      std::swap(e.PointA, e.PointB);
    }
    return e;
  }

  /// The point that stands for skin point `v` on the side of fragment `side`: v itself on
  /// its own side, else one copy of v (where it is), shared by all its polygons; `toward`
  /// is the other end of an edge whose end at v is on that side.
  std::int64_t On(std::int64_t v, std::int64_t side, std::int64_t toward)
  {
    if (this->Fragment[v] == side)
    {
      return v;
    }
    const auto found = this->Copies.find({ v, side });
    if (found != this->Copies.end())
    {
      return found->second;
    }
    const std::int64_t id = this->Add({ v, toward, 0.0, side, Nudge });
    this->Copies.emplace(std::make_pair(v, side), id);
    return id;
  }

private:
  Edge Bisect(std::int64_t u, std::int64_t w);

  std::int64_t Add(const SkinCutPoint& point)
  {
    this->Cut.Added.push_back(point);
    return static_cast<std::int64_t>(this->NumberOfPoints + this->Cut.Added.size() - 1);
  }

  std::int64_t At(std::int64_t u, std::int64_t w, double t) const
  {
    double x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = this->Rest[3 * u + k] + t * (this->Rest[3 * w + k] - this->Rest[3 * u + k]);
    }
    return this->FragmentAt(x);
  }

  const double* Rest;
  std::size_t NumberOfPoints;
  const std::vector<std::int64_t>& Fragment;
  const std::function<std::int64_t(const double*)>& FragmentAt;
  SkinCut& Cut;
  std::map<std::pair<std::int64_t, std::int64_t>, Edge> Known;
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> Copies; ///< (point, side)
};

} // namespace

namespace
{

/// The fragments at the edge's ends and, where they differ, where it crosses the crack:
/// bisection in rest space.
Cutter::Edge Cutter::Bisect(std::int64_t u, std::int64_t w)
{
  Edge e;
  double t0 = Nudge, t1 = 1.0 - Nudge;
  e.FromA = this->At(u, w, t0);
  e.FromB = this->At(u, w, t1);
  if (e.FromA == e.FromB)
  {
    return e;
  }
  std::int64_t f1 = e.FromB;
  for (int i = 0; i < Bisections; ++i)
  {
    const double t = 0.5 * (t0 + t1);
    const std::int64_t f = this->At(u, w, t);
    if (f == e.FromA)
    {
      t0 = t;
    }
    else
    {
      t1 = t;
      f1 = f;
    }
  }
  // a crossing at an end is the crack through that skin point: the edge is the other
  // end's side all along, and the point's polygons split at it (On)
  if (t1 <= 2.0 * Nudge)
  {
    e.FromA = e.FromB;
    return e;
  }
  if (t0 >= 1.0 - 2.0 * Nudge)
  {
    e.FromB = e.FromA;
    return e;
  }
  if (f1 == e.FromB) // (else a third fragment between them: no crossing, the polygon stays)
  {
    e.PointA = this->Add({ u, w, t0, e.FromA, t0 });
    e.PointB = this->Add({ u, w, t1, e.FromB, t1 });
  }
  return e;
}

} // namespace

namespace
{
/**
 * A polygon's corners (n, with its edges' classes) split by side: each side's corners with
 * the point where the walk leaves it (exit) and the one where it comes back (entry); the
 * rim is the edge exit -> entry of its part.
 */
void SplitAtCrack(const std::int64_t* corner,
  std::size_t n,
  const std::vector<Cutter::Edge>& edges,
  Cutter& cutter,
  std::map<std::int64_t, std::vector<std::int64_t>>& parts,
  std::map<std::int64_t, std::int64_t>& exitOf,
  std::map<std::int64_t, std::int64_t>& entryOf)
{
  auto append = [&](std::int64_t side, std::int64_t point)
  {
    std::vector<std::int64_t>& part = parts[side];
    if (part.empty() || part.back() != point)
    {
      part.push_back(point);
    }
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::int64_t c = corner[i], next = corner[(i + 1) % n];
    const std::int64_t previous = corner[(i + n - 1) % n];
    const Cutter::Edge& e = edges[i];
    const std::int64_t arriving = edges[(i + n - 1) % n].FromB;
    if (arriving != e.FromA) // the crack passes through this corner
    {
      const std::int64_t out = cutter.On(c, arriving, previous);
      const std::int64_t in = cutter.On(c, e.FromA, next);
      append(arriving, out);
      append(e.FromA, in);
      exitOf[arriving] = out;
      entryOf[e.FromA] = in;
    }
    else
    {
      append(e.FromA, cutter.On(c, e.FromA, next));
    }
    if (e.FromA != e.FromB) // ... or through this edge
    {
      append(e.FromA, e.PointA);
      append(e.FromB, e.PointB);
      exitOf[e.FromA] = e.PointA;
      entryOf[e.FromB] = e.PointB;
    }
  }
}
} // namespace

namespace
{
/// The rims of each fragment chained into loops (`edges`: exit -> entry point of each cut
/// polygon's side), reversed so that a cap made of them faces out of the fragment.
void ChainRims(
  const std::map<std::int64_t, std::vector<std::pair<std::int64_t, std::int64_t>>>& edges,
  const std::unordered_map<std::int64_t, std::int64_t>& polygonOfEdge,
  SkinCut& cut)
{
  for (const auto& fragmentEdges : edges)
  {
    std::map<std::int64_t, std::int64_t> next;
    for (const auto& e : fragmentEdges.second)
    {
      next.emplace(e.first, e.second);
    }
    while (!next.empty())
    {
      const std::int64_t start = next.begin()->first;
      std::vector<std::int64_t> loop{ start };
      std::int64_t at = next.begin()->second;
      next.erase(next.begin());
      bool closed = false;
      while (true)
      {
        if (at == start)
        {
          closed = true;
          break;
        }
        const auto step = next.find(at);
        if (step == next.end())
        {
          break; // an open rim (beside a polygon left whole): no cap
        }
        loop.push_back(at);
        at = step->second;
        next.erase(step);
      }
      if (closed && loop.size() >= 3)
      {
        std::reverse(loop.begin(), loop.end());
        cut.RimPolygon.push_back(polygonOfEdge.at(start));
        cut.Rims.push_back(std::move(loop));
        cut.RimFragment.push_back(fragmentEdges.first);
      }
    }
  }
}
} // namespace

SkinCut CutAlongCracks(const std::int64_t* offsets,
  const std::int64_t* points,
  std::size_t numberOfPolygons,
  const double* rest,
  std::size_t numberOfPoints,
  const std::vector<std::int64_t>& fragment,
  const std::function<std::int64_t(const double* x)>& fragmentAt)
{
  SkinCut cut;
  Cutter cutter(rest, numberOfPoints, fragment, fragmentAt, cut);
  std::map<std::int64_t, std::vector<std::pair<std::int64_t, std::int64_t>>> rims;
  std::unordered_map<std::int64_t, std::int64_t> polygonOfRim; // rim start -> input polygon
  auto keep = [&](const std::int64_t* first, const std::int64_t* last, std::size_t parent)
  {
    cut.Points.insert(cut.Points.end(), first, last);
    cut.Offsets.push_back(static_cast<std::int64_t>(cut.Points.size()));
    cut.Parent.push_back(static_cast<std::int64_t>(parent));
  };
  // only the polygons near a crack are looked at: those with a corner of a polygon whose
  // corners lie in two fragments (so that a skin point on the crack is treated alike by
  // all its polygons); the others are kept as they are, at the cost of a look at their
  // corners' fragments
  std::vector<char> nearCrack(numberOfPoints, 0);
  for (std::size_t p = 0; p < numberOfPolygons; ++p)
  {
    bool differ = false;
    for (std::int64_t k = offsets[p] + 1; k < offsets[p + 1] && !differ; ++k)
    {
      differ = fragment[points[k]] != fragment[points[offsets[p]]];
    }
    for (std::int64_t k = offsets[p]; differ && k < offsets[p + 1]; ++k)
    {
      nearCrack[points[k]] = 1;
    }
  }
  std::vector<Cutter::Edge> edges;
  for (std::size_t p = 0; p < numberOfPolygons; ++p)
  {
    const std::int64_t* corner = points + offsets[p];
    const auto n = static_cast<std::size_t>(offsets[p + 1] - offsets[p]);
    bool unbound = false, oneSide = true, near = false;
    for (std::size_t i = 0; i < n; ++i)
    {
      unbound = unbound || fragment[corner[i]] < 0;
      oneSide = oneSide && fragment[corner[i]] == fragment[corner[0]];
      near = near || nearCrack[corner[i]];
    }
    if (unbound || n < 3 || !near)
    {
      keep(corner, corner + n, p);
      continue;
    }
    // the sides along the polygon: edge i from corner i (FromA) to corner i + 1 (FromB);
    // a side change inside an edge, or at a corner (a corner on the crack)
    edges.clear();
    std::vector<std::int64_t> sides;
    std::size_t changes = 0;
    bool cuttable = true;
    for (std::size_t i = 0; i < n; ++i)
    {
      edges.push_back(cutter.Classify(corner[i], corner[(i + 1) % n]));
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const Cutter::Edge& e = edges[i];
      const Cutter::Edge& before = edges[(i + n - 1) % n];
      for (std::int64_t f : { e.FromA, e.FromB })
      {
        if (std::find(sides.begin(), sides.end(), f) == sides.end())
        {
          sides.push_back(f);
        }
      }
      changes += (e.FromA != e.FromB ? 1 : 0) + (before.FromB != e.FromA ? 1 : 0);
      cuttable = cuttable && (e.FromA == e.FromB || e.PointA >= 0);
    }
    if (sides.size() == 1) // whole on one side: its corners there (copies of the others')
    {
      if (oneSide && sides[0] == fragment[corner[0]])
      {
        keep(corner, corner + n, p);
        continue;
      }
      std::vector<std::int64_t> part;
      for (std::size_t i = 0; i < n; ++i)
      {
        part.push_back(cutter.On(corner[i], sides[0], corner[(i + 1) % n]));
      }
      keep(part.data(), part.data() + n, p);
      continue;
    }
    if (sides.size() != 2 || changes != 2 || !cuttable)
    {
      ++cut.Spanning;
      keep(corner, corner + n, p);
      continue;
    }
    std::map<std::int64_t, std::vector<std::int64_t>> parts;
    std::map<std::int64_t, std::int64_t> exitOf, entryOf;
    SplitAtCrack(corner, n, edges, cutter, parts, exitOf, entryOf);
    for (const std::int64_t side : sides)
    {
      std::vector<std::int64_t>& part = parts[side];
      if (part.size() > 1 && part.front() == part.back())
      {
        part.pop_back();
      }
      if (part.size() >= 3)
      {
        keep(part.data(), part.data() + part.size(), p);
      }
      if (exitOf.at(side) != entryOf.at(side))
      {
        rims[side].push_back({ exitOf.at(side), entryOf.at(side) });
        polygonOfRim[exitOf.at(side)] = static_cast<std::int64_t>(p);
      }
    }
  }
  ChainRims(rims, polygonOfRim, cut);
  return cut;
}

std::vector<std::int64_t> TriangulateRim(const std::vector<double>& loop)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::int64_t, Kernel>;
  using FaceInfo = int; // nesting level: odd inside the loop
  using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel,
    CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>>;
  using Data = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
  using Triangulation =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, Data, CGAL::No_constraint_intersection_tag>;
  const std::size_t n = loop.size() / 2;
  std::vector<std::int64_t> triangles;
  if (n < 3)
  {
    return triangles;
  }
  Triangulation cdt;
  std::vector<Triangulation::Vertex_handle> handles(n);
  try
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      handles[i] = cdt.insert(Kernel::Point_2(loop[2 * i], loop[2 * i + 1]));
      handles[i]->info() = static_cast<std::int64_t>(i);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      if (handles[i] != handles[(i + 1) % n])
      {
        cdt.insert_constraint(handles[i], handles[(i + 1) % n]);
      }
    }
  }
  catch (const std::exception&)
  {
    return triangles; // the loop crosses itself in its plane
  }
  if (cdt.number_of_vertices() != n)
  {
    return triangles; // points that coincide in the plane
  }
  // the faces' nesting levels from the infinite face (CGAL's polygon triangulation example)
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
  {
    f->info() = -1;
  }
  cdt.infinite_face()->info() = 0;
  std::list<Triangulation::Face_handle> level{ cdt.infinite_face() };
  for (int depth = 0; !level.empty(); ++depth)
  {
    std::list<Triangulation::Face_handle> next;
    while (!level.empty())
    {
      const Triangulation::Face_handle f = level.front();
      level.pop_front();
      for (int e = 0; e < 3; ++e)
      {
        const Triangulation::Face_handle g = f->neighbor(e);
        if (g->info() != -1)
        {
          continue;
        }
        if (cdt.is_constrained({ f, e }))
        {
          g->info() = depth + 1;
          next.push_back(g);
        }
        else
        {
          g->info() = depth;
          level.push_back(g);
        }
      }
    }
    level.swap(next);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (f->info() % 2 == 1)
    {
      for (int k = 0; k < 3; ++k)
      {
        triangles.push_back(f->vertex(k)->info());
      }
    }
  }
  return triangles;
}
} // namespace mgm
