// SPDX-License-Identifier: AGPL-3.0-or-later
// CGAL repair of self-intersecting surfaces (declared in MGMTetrahedralization.h); kept in
// its own translation unit because CGAL's corefinement headers are slow to compile.
#include "MGMTetrahedralization.h"

#include "MGMError.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <iterator>

namespace mgm
{
std::size_t RepairSelfIntersections(std::vector<double>& points, std::vector<std::int64_t>& triangles)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  namespace PMP = CGAL::Polygon_mesh_processing;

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
      static_cast<std::size_t>(triangles[t + 1]), static_cast<std::size_t>(triangles[t + 2]) });
  }
  PMP::orient_polygon_soup(soupPoints, soupFaces);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soupPoints, soupFaces, mesh);

  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  if (pairs.empty())
  {
    return 0;
  }
  if (!PMP::experimental::autorefine_and_remove_self_intersections(mesh))
  {
    PMP::experimental::remove_self_intersections(mesh);
  }
  if (PMP::does_self_intersect(mesh))
  {
    throw Error("the surface has " + std::to_string(pairs.size()) +
      " pairs of intersecting triangles and CGAL could not repair all of them; "
      "fix the surface in a mesh editor.");
  }
  points.clear();
  std::vector<std::int64_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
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
