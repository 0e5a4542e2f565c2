// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTetrahedralization.h"

#include "MGMError.h"

#include <tetgen.h> // TETLIBRARY is defined by the build (MGM::CoreDependencies)

#include <sstream>
#include <string>

namespace mgm
{
namespace
{
std::string TetGenDiagnosis(int code)
{
  switch (code)
  {
    case 1:
      return "out of memory";
    case 2:
      return "internal error in TetGen";
    case 3:
      return "the surface intersects itself; enable the self-intersection repair or fix the "
             "surface";
    case 4:
      return "the surface has a feature smaller than TetGen's tolerance";
    case 5:
      return "two very close input facets; the surface is nearly degenerate";
    case 10:
      return "the input has duplicated or degenerate faces";
    default:
      return "TetGen error code " + std::to_string(code);
  }
}
} // namespace

TetrahedralMesh Tetrahedralize(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles,
  const TetrahedralizationParameters& parameters)
{
  const std::size_t numberOfPoints = points.size() / 3;
  const std::size_t numberOfTriangles = triangles.size() / 3;
  if (numberOfPoints < 4 || numberOfTriangles < 4)
  {
    throw Error("the surface has " + std::to_string(numberOfPoints) + " points and " +
                std::to_string(numberOfTriangles) +
                " triangles: a closed surface needs at least 4 of each.");
  }
  for (std::int64_t id : triangles)
  {
    if (id < 0 || static_cast<std::size_t>(id) >= numberOfPoints)
    {
      throw Error("a triangle refers to point " + std::to_string(id) + " of " +
                  std::to_string(numberOfPoints) + ".");
    }
  }
  const SurfaceDefects defects = InspectSurface(points, triangles);
  if (defects.IntersectingPairs > 0)
  {
    throw Error("the surface intersects itself (" + std::to_string(defects.IntersectingPairs) +
                " pairs of triangles); enable the self-intersection repair or fix the surface.");
  }
  if (defects.Holes > 0)
  {
    throw Error("the surface is not closed (" + std::to_string(defects.Holes) +
                " holes): only a closed surface bounds a volume; close it first.");
  }
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(numberOfPoints);
  in.pointlist = new REAL[points.size()];
  std::copy(points.begin(), points.end(), in.pointlist);
  in.numberoffacets = static_cast<int>(numberOfTriangles);
  in.facetlist = new tetgenio::facet[numberOfTriangles];
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int c = 0; c < 3; ++c)
    {
      f.polygonlist[0].vertexlist[c] = static_cast<int>(triangles[3 * t + c]);
    }
  }
  std::ostringstream switches;
  switches.precision(17);
  switches << "pzQ";
  if (parameters.PreserveSurface)
  {
    switches << "Y";
  }
  if (parameters.RadiusEdgeRatio > 0.0)
  {
    switches << "q" << parameters.RadiusEdgeRatio;
  }
  if (parameters.MaximumVolume > 0.0)
  {
    switches << "a" << parameters.MaximumVolume;
  }
  std::string s = switches.str();
  try
  {
    tetrahedralize(&s[0], &in, &out);
  }
  catch (int code)
  {
    throw Error("TetGen could not tetrahedralize the surface: " + TetGenDiagnosis(code) + ".");
  }
  TetrahedralMesh mesh;
  mesh.Points.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  mesh.Tetrahedra.resize(4 * static_cast<std::size_t>(out.numberoftetrahedra));
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      mesh.Tetrahedra[4 * t + c] = out.tetrahedronlist[t * out.numberofcorners + c];
    }
  }
  return mesh;
}
} // namespace mgm
