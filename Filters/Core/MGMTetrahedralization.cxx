// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMTetrahedralization.h"

#include "MGMError.h"
#include "MGMGeometry.h"
#include "MGMValidation.h"

#include <tetgen.h> // TETLIBRARY is defined by the build (MGM::CoreDependencies)

#include <algorithm>
#include <cmath>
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

std::string CheckSurfacePoints(const std::vector<double>& points)
{
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const double x = points[i];
    if (!(std::fabs(x) <= TetGenCoordinateLimit))
    {
      return "the surface point " + std::to_string(i / 3) + " has the coordinate " + Number(x) +
             (std::isfinite(x) ? "; TetGen works within +-1e15: rescale the surface."
                               : "; remove the point (even unused points reach TetGen) or fix it.");
    }
  }
  return std::string();
}

std::string CheckSurface(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles)
{
  const std::size_t numberOfPoints = points.size() / 3;
  const std::size_t numberOfTriangles = triangles.size() / 3;
  if (numberOfPoints < 4 || numberOfTriangles < 4)
  {
    return "the surface has " + std::to_string(numberOfPoints) + " points and " +
           std::to_string(numberOfTriangles) +
           " triangles: a closed surface needs at least 4 of each.";
  }
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    const std::int64_t id = triangles[k];
    if (id < 0 || static_cast<std::size_t>(id) >= numberOfPoints)
    {
      return "triangle " + std::to_string(k / 3) + " refers to point " + std::to_string(id) +
             " but the surface has " + std::to_string(numberOfPoints) +
             " points; fix the triangles (point ids are 0-based).";
    }
  }
  return CheckSurfacePoints(points);
}

std::string CheckTetrahedralizationParameters(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles,
  const TetrahedralizationParameters& parameters)
{
  std::string problem = CheckFinite({ { "RadiusEdgeRatio", parameters.RadiusEdgeRatio },
    { "MaximumVolume", parameters.MaximumVolume } });
  if (!problem.empty())
  {
    return problem;
  }
  if (parameters.RadiusEdgeRatio > 0.0 && parameters.RadiusEdgeRatio < SmallestRadiusEdgeRatio)
  {
    return "RadiusEdgeRatio is " + Number(parameters.RadiusEdgeRatio) +
           ": TetGen's refinement does not end below 1.1; give 1.1 or more (1.4 is a good "
           "default), or 0 for no quality refinement.";
  }
  if (parameters.MaximumVolume > 0.0)
  {
    // the enclosed volume (divergence theorem), and about two tetrahedra per MaximumVolume
    double volume = 0.0;
    const double origin[3] = { 0.0, 0.0, 0.0 };
    for (std::size_t t = 0; 3 * t + 2 < triangles.size(); ++t)
    {
      volume += TetrahedronVolume(origin,
        &points[3 * triangles[3 * t]],
        &points[3 * triangles[3 * t + 1]],
        &points[3 * triangles[3 * t + 2]]);
    }
    const double tetrahedra = 2.0 * std::fabs(volume) / parameters.MaximumVolume;
    // TetGen keeps about 300 bytes per tetrahedron (its mesh, the points, the output)
    problem = CheckMemory(300.0 * tetrahedra,
      "MaximumVolume " + Number(parameters.MaximumVolume) + " in a volume of " +
        Number(std::fabs(volume)) + " (about " + Number(std::round(tetrahedra)) + " tetrahedra)",
      "raise MaximumVolume");
  }
  return problem;
}

TetrahedralMesh Tetrahedralize(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles,
  const TetrahedralizationParameters& parameters)
{
  const std::size_t numberOfPoints = points.size() / 3;
  const std::size_t numberOfTriangles = triangles.size() / 3;
  std::string problem = CheckSurface(points, triangles);
  if (problem.empty())
  {
    problem = CheckTetrahedralizationParameters(points, triangles, parameters);
  }
  if (!problem.empty())
  {
    throw Error(problem);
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
  if (parameters.MaximumVolume > 0.0)
  {
    double largest = 0.0;
    for (int t = 0; t < out.numberoftetrahedra; ++t)
    {
      const int* v = &out.tetrahedronlist[t * out.numberofcorners];
      largest = std::max(largest,
        std::fabs(TetrahedronVolume(&mesh.Points[3 * v[0]],
          &mesh.Points[3 * v[1]],
          &mesh.Points[3 * v[2]],
          &mesh.Points[3 * v[3]])));
    }
    if (largest > parameters.MaximumVolume * (1.0 + 1e-9))
    {
      throw Error("MaximumVolume " + Number(parameters.MaximumVolume) +
                  " is not met: the largest tetrahedron has volume " + Number(largest) +
                  (parameters.PreserveSurface
                      ? ", as TetGen adds no point on the surface when PreserveSurface is on; "
                        "turn PreserveSurface off, or give a finer surface."
                      : "; give a finer surface."));
    }
  }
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
