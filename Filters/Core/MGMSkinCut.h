// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMSkinCut.h
 * @brief The skin cut where the mesh tore (paper 4.3 makes the cracks; the skin breaks
 * along them): each skin polygon whose corners lie in two fragments is split along the
 * crack, in rest coordinates, and the rims this opens are returned as loops to cap.
 *
 * Each edge's ends are classified from inside the edge (1e-6 of its length in), the same
 * for both polygons of the edge, so a skin point on a crack face takes each edge's side. An
 * edge whose ends lie in different fragments crosses the crack where the fragment that
 * holds its points changes: found by bisection at rest (to 1e-9 of its length), giving two
 * new points, one on each side; a point on the crack stands for its own side and one copy
 * of it for the other, shared by its polygons. A polygon with two side changes is split in
 * two: the corners of each side with their crossing points, in the polygon's order
 * (orientation kept). Polygons across three fragments or with more changes stay whole
 * (counted). Only the polygons near a crack are looked at (those that share a point with a
 * polygon across two fragments): the cut costs in proportion to them.
 */
#ifndef MGMSkinCut_h
#define MGMSkinCut_h

#include <cstdint>
#include <functional>
#include <vector>

namespace mgm
{
/// A point the cut adds: on the skin edge (A, B) at parameter T (rest position A + T (B -
/// A)), on the side of fragment Fragment, which holds the point at parameter Locate.
struct SkinCutPoint
{
  std::int64_t A, B;
  double T;
  std::int64_t Fragment;
  double Locate;
};

struct SkinCut
{
  std::vector<SkinCutPoint> Added;                ///< point numberOfPoints + k is Added[k]
  std::vector<std::int64_t> Offsets{ 0 }, Points; ///< the polygons after the cut
  std::vector<std::int64_t> Parent;               ///< per polygon, the input polygon it is of
  /// The rims the cut opened, as loops of points (each loop in the order that caps it
  /// with the fragment's outward orientation), and the fragment and a polygon of each.
  std::vector<std::vector<std::int64_t>> Rims;
  std::vector<std::int64_t> RimFragment, RimPolygon;
  std::size_t Spanning = 0; ///< polygons that span a crack but were left whole
};

/**
 * Cut `numberOfPolygons` polygons (CSR `offsets`, `points`, indices into `rest`, xyz) whose
 * points lie in fragments `fragment` (-1: not bound, never cut). `fragmentAt(x)` gives the
 * fragment holding the rest position x (the same answer for the same x).
 */
SkinCut CutAlongCracks(const std::int64_t* offsets,
  const std::int64_t* points,
  std::size_t numberOfPolygons,
  const double* rest,
  std::size_t numberOfPoints,
  const std::vector<std::int64_t>& fragment,
  const std::function<std::int64_t(const double* x)>& fragmentAt);
/**
 * The triangles (indices into `loop`) that fill a rim: a closed loop of points (xy, in
 * the rim's plane, counter-clockwise), every point kept (collinear ones too, so that the
 * cap shares every rim edge with the skin): CGAL's constrained Delaunay triangulation of
 * the loop, the faces inside it; counter-clockwise like the loop. Empty if the loop
 * crosses itself in the plane.
 */
std::vector<std::int64_t> TriangulateRim(const std::vector<double>& loop);
} // namespace mgm

#endif
