// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL repair of self-intersecting surfaces (declared in MGMTetrahedralization.h); kept in
// its own translation unit because CGAL's corefinement headers are slow to compile.
#include "MGMTetrahedralization.h"

#include "MGMError.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <iterator>
#include <map>

namespace mgm
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

Mesh ToSurfaceMesh(const std::vector<double>& points, const std::vector<std::int64_t>& triangles)
{
  std::vector<Point> soupPoints;
  soupPoints.reserve(points.size() / 3);
  for (std::size_t i = 0; i + 2 < points.size(); i += 3)
  {
    soupPoints.emplace_back(points[i], points[i + 1], points[i + 2]);
  }
  std::vector<std::array<std::size_t, 3>> soupFaces;
  soupFaces.reserve(triangles.size() / 3);
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    soupFaces.push_back({ static_cast<std::size_t>(triangles[t]),
      static_cast<std::size_t>(triangles[t + 1]),
      static_cast<std::size_t>(triangles[t + 2]) });
  }
  PMP::orient_polygon_soup(soupPoints, soupFaces);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soupPoints, soupFaces, mesh);
  return mesh;
}
} // namespace

SurfaceDefects InspectSurface(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles)
{
  const Mesh mesh = ToSurfaceMesh(points, triangles);
  SurfaceDefects defects;
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  defects.IntersectingPairs = pairs.size();
  std::vector<Mesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
  defects.Holes = holes.size();
  return defects;
}

std::size_t MergeCoincidentPoints(std::vector<double>& points, std::vector<std::int64_t>& triangles)
{
  const std::size_t n = points.size() / 3;
  std::map<std::array<double, 3>, std::int64_t> first; // (each place's first point, in order)
  std::vector<std::int64_t> renumbered(n);
  std::vector<double> kept;
  kept.reserve(points.size());
  for (std::size_t p = 0; p < n; ++p)
  {
    std::array<double, 3> at{
      points[3 * p] + 0.0, points[3 * p + 1] + 0.0, points[3 * p + 2] + 0.0
    };
    const auto found = first.emplace(at, static_cast<std::int64_t>(kept.size() / 3));
    if (found.second)
    {
      kept.insert(kept.end(), at.begin(), at.end());
    }
    renumbered[p] = found.first->second;
  }
  const std::size_t merged = n - kept.size() / 3;
  if (merged == 0)
  {
    return 0;
  }
  std::vector<std::int64_t> remaining;
  remaining.reserve(triangles.size());
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const std::int64_t a = renumbered[triangles[t]], b = renumbered[triangles[t + 1]],
                       c = renumbered[triangles[t + 2]];
    if (a != b && b != c && a != c)
    {
      remaining.insert(remaining.end(), { a, b, c });
    }
  }
  points.swap(kept);
  triangles.swap(remaining);
  return merged;
}

std::size_t RepairSelfIntersections(std::vector<double>& points,
  std::vector<std::int64_t>& triangles)
{
  const std::string problem = CheckSurface(points, triangles);
  if (!problem.empty())
  {
    throw Error(problem);
  }
  Mesh mesh = ToSurfaceMesh(points, triangles);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  if (pairs.empty())
  {
    return 0;
  }
  // Close the holes first: the local removal re-fills what it cuts out, which needs a
  // closed neighbourhood. (Autorefinement keeps only the outer hull of such surfaces.)
  std::vector<Mesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
  for (Mesh::Halfedge_index hole : holes)
  {
    PMP::triangulate_hole(mesh, hole, CGAL::Emptyset_iterator());
  }
  const std::size_t facesBefore = mesh.number_of_faces();
  PMP::experimental::remove_self_intersections(mesh);
  if (PMP::does_self_intersect(mesh) || !CGAL::is_closed(mesh) ||
      mesh.number_of_faces() < facesBefore / 2)
  {
    throw Error(
      "the surface has " + std::to_string(pairs.size()) +
      " pairs of intersecting triangles and CGAL could not repair them into a closed surface; "
      "fix the surface in a mesh editor.");
  }
  points.clear();
  std::vector<std::int64_t> index(
    mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
  std::int64_t next = 0;
  for (Mesh::Vertex_index v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    points.insert(points.end(), { p.x(), p.y(), p.z() });
    index[v] = next++;
  }
  triangles.clear();
  for (Mesh::Face_index f : mesh.faces())
  {
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      triangles.push_back(index[v]);
    }
  }
  return pairs.size();
}
} // namespace mgm
