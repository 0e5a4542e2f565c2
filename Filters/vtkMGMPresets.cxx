// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMPresets.h"

#include "vtkMGMFilter.h"
#include "vtkMGMFlood.h"
#include "vtkMGMGaussianKernel.h"
#include "vtkMGMMotionMap.h"
#include "vtkMGMTear.h"
#include "vtkMGMThinPlateSplineKernel.h"

#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkMGMPresets);

namespace
{
enum class Kernel
{
  None,
  Gaussian,
  ThinPlate
};

/// One preset: what it sets on each stage. Distances in particle spacings.
struct Preset
{
  const char* Name;
  const char* Citation;
  const char* Classification;
  const char* Description;
  // flood (4.1.1)
  int Metric;
  int K; ///< MaximumNumberOfParticles
  // filtering (4.1.2)
  int Mode;
  int Count;
  double Radius; ///< > 0: INTERVAL [0, Radius spacings] of absolute weights
  // motion (4.2)
  int Method;
  Kernel Function;
  double Width; ///< the kernel's support in spacings: ShapeParameter = 1 / (Width spacing)
  // events (4.3)
  bool Tears;
};

using F = vtkMGMFlood;
using S = vtkMGMFilter;
using M = vtkMGMMotionMap;

// clang-format off
const Preset Presets[] = {
  // name, citation, Table 1 classification, description,
  // flood: metric, K; filtering: mode, count, radius (spacings); motion: method, kernel,
  // width (spacings); events
  { "MKN04",
    "Mueller, Keiser, Nealen, Pauly, Gross, Alexa: Point based animation of elastic, "
    "plastic and melting objects, SCA 2004",
    "geometrical / distance based / shape matching / no events",
    "Euclidean distances, the particles within 2 spacings, rigid shape matching per cluster",
    F::GEOMETRIC, 16,   S::INTERVAL, 0, 2.0,   M::SHAPE_MATCHING, Kernel::None, 0,   false },
  { "PKA05",
    "Pauly, Keiser, Adams, Dutre, Gross, Guibas: Meshless animation of fracturing "
    "solids, SIGGRAPH 2005",
    "topological / distance based / shape matching / events",
    "distances inside the material (flood over the edges, arcs weigh their length), the "
    "particles within 2.5 spacings, rigid shape matching, tears",
    F::HYBRID, 16,   S::INTERVAL, 0, 2.5,   M::SHAPE_MATCHING, Kernel::None, 0,   true },
  { "MHTG05",
    "Mueller, Heidelberger, Teschner, Gross: Meshless deformations based on shape "
    "matching, SIGGRAPH 2005",
    "topological / particles within volumes / shape matching / no events",
    "topological flood, the particles inside the volumes around each vertex, rigid shape "
    "matching",
    F::TOPOLOGICAL, 16,   S::INSIDE_VOLUME, 0, 0,   M::SHAPE_MATCHING, Kernel::None, 0,   false },
  { "MHHR07",
    "Mueller, Heidelberger, Hennix, Ratcliff: Position based dynamics, JVCIR 2007",
    "geometrical / one particle per vertex / direct / events",
    "each vertex follows its nearest particle (direct mapping), tears",
    F::GEOMETRIC, 1,   S::NEAREST, 0, 0,   M::MEAN, Kernel::None, 0,   true },
  { "RJ07",
    "Rivers, James: FastLSM: fast lattice shape matching for robust real-time "
    "deformation, SIGGRAPH 2007",
    "geometrical / distance based / shape matching / events",
    "Euclidean distances, the particles within 1.75 spacings (small lattice regions), rigid "
    "shape matching, tears",
    F::GEOMETRIC, 16,   S::INTERVAL, 0, 1.75,   M::SHAPE_MATCHING, Kernel::None, 0,   true },
  { "ACF07-SOFA",
    "Allard, Cotin, Faure, Bensoussan, Poyer, Duriez, Delingette, Grisoni: SOFA, "
    "an open source framework for medical simulation, MMVR 2007",
    "geometrical / keep 4 non-planar / barycentric / events",
    "the 4 nearest particles that are not coplanar, barycentric coordinates (SOFA's "
    "barycentric mapping), tears",
    F::GEOMETRIC, 16,   S::NON_PLANAR, 4, 0,   M::BARYCENTRIC, Kernel::None, 0,   true },
  { "SOG08",
    "Steinemann, Otaduy, Gross: Fast adaptive shape matching deformations, SCA 2008",
    "geometrical / distance based / shape matching / events",
    "Euclidean distances, the particles within 2.5 spacings (large regions), rigid shape "
    "matching, tears",
    F::GEOMETRIC, 24,   S::INTERVAL, 0, 2.5,   M::SHAPE_MATCHING, Kernel::None, 0,   true },
  { "AOW08",
    "Adams, Ovsjanikov, Wand, Seidel, Guibas: Meshless modeling of deformable shapes "
    "and their motion, SCA 2008",
    "topological / keep at least 4 non-planar / shape matching / no events",
    "topological flood, the 4 best particles that are not coplanar, rigid shape matching",
    F::TOPOLOGICAL, 16,   S::NON_PLANAR, 4, 0,   M::SHAPE_MATCHING, Kernel::None, 0,   false },
  { "Fig7-AtLeast10-GaussianRBF",
    "Jund et al. 2012, Figure 7, left column, first row",
    "topological / at least 10 / RBF (Gaussian) / no events",
    "topological flood, at least 10 particles, RBF with a Gaussian of 3 spacings and an "
    "affine term",
    F::TOPOLOGICAL, 10,   S::AT_LEAST, 10, 0,   M::RBF, Kernel::Gaussian, 3.0,   false },
  { "Fig7-AtLeast24-GaussianRBF",
    "Jund et al. 2012, Figure 7, right column, first row",
    "topological / at least 24 / RBF (Gaussian) / no events",
    "topological flood, at least 24 particles, RBF with a Gaussian of 3 spacings and an "
    "affine term",
    F::TOPOLOGICAL, 24,   S::AT_LEAST, 24, 0,   M::RBF, Kernel::Gaussian, 3.0,   false },
  { "Fig7-AtLeast10-SplineRBF",
    "Jund et al. 2012, Figure 7, left column, second row",
    "topological / at least 10 / RBF (thin-plate spline) / no events",
    "topological flood, at least 10 particles, thin-plate spline RBF with an affine term",
    F::TOPOLOGICAL, 10,   S::AT_LEAST, 10, 0,   M::RBF, Kernel::ThinPlate, 0,   false },
  { "Fig7-AtLeast24-SplineRBF",
    "Jund et al. 2012, Figure 7, right column, second row",
    "topological / at least 24 / RBF (thin-plate spline) / no events",
    "topological flood, at least 24 particles, thin-plate spline RBF with an affine term",
    F::TOPOLOGICAL, 24,   S::AT_LEAST, 24, 0,   M::RBF, Kernel::ThinPlate, 0,   false },
  { "Fig7-AtLeast10-Mean",
    "Jund et al. 2012, Figure 7, left column, third row",
    "topological / at least 10 / mean / no events",
    "topological flood, at least 10 particles, their mean displacement",
    F::TOPOLOGICAL, 10,   S::AT_LEAST, 10, 0,   M::MEAN, Kernel::None, 0,   false },
  { "Fig7-AtLeast24-Mean",
    "Jund et al. 2012, Figure 7, right column, third row",
    "topological / at least 24 / mean / no events",
    "topological flood, at least 24 particles, their mean displacement",
    F::TOPOLOGICAL, 24,   S::AT_LEAST, 24, 0,   M::MEAN, Kernel::None, 0,   false },
  { "Fig8-GaussianRBF-Wrinkles",
    "Jund et al. 2012, Figure 8, bottom right",
    "geometrical / 8 best / RBF (narrow Gaussian) / no events",
    "Euclidean distances, the 8 nearest particles, RBF with a Gaussian of half a spacing: "
    "wrinkles where the particles are sparse",
    F::GEOMETRIC, 8,   S::COUNT, 8, 0,   M::RBF, Kernel::Gaussian, 0.5,   false },
  { "Fig8-ShapeMatching-Clusters",
    "Jund et al. 2012, Figure 8, middle right",
    "geometrical / 4 best / shape matching / no events",
    "Euclidean distances, the 4 nearest particles, rigid shape matching: a localised "
    "mapping that moves clusters",
    F::GEOMETRIC, 4,   S::COUNT, 4, 0,   M::SHAPE_MATCHING, Kernel::None, 0,   false },
  { "Fig8-SplineRBF-Smooth",
    "Jund et al. 2012, Figure 8, top right",
    "geometrical / 16 best / RBF (thin-plate spline) / no events",
    "Euclidean distances, the 16 nearest particles, thin-plate spline RBF with an affine "
    "term: a smooth interpolation",
    F::GEOMETRIC, 16,   S::COUNT, 16, 0,   M::RBF, Kernel::ThinPlate, 0,   false },
};
// clang-format on

const int NumberOfPresets = static_cast<int>(sizeof(Presets) / sizeof(Presets[0]));

const Preset* At(int i)
{
  return i >= 0 && i < NumberOfPresets ? &Presets[i] : nullptr;
}
} // namespace

int vtkMGMPresets::GetNumberOfPresets()
{
  return NumberOfPresets;
}

const char* vtkMGMPresets::GetName(int i)
{
  return At(i) ? At(i)->Name : nullptr;
}

const char* vtkMGMPresets::GetCitation(int i)
{
  return At(i) ? At(i)->Citation : nullptr;
}

const char* vtkMGMPresets::GetClassification(int i)
{
  return At(i) ? At(i)->Classification : nullptr;
}

const char* vtkMGMPresets::GetDescription(int i)
{
  return At(i) ? At(i)->Description : nullptr;
}

bool vtkMGMPresets::GetTears(int i)
{
  return At(i) && At(i)->Tears;
}

int vtkMGMPresets::FindPreset(const char* name)
{
  for (int i = 0; name && i < NumberOfPresets; ++i)
  {
    if (std::strcmp(name, Presets[i].Name) == 0)
    {
      return i;
    }
  }
  return -1;
}

std::string vtkMGMPresets::GetNames()
{
  std::string names;
  for (int i = 0; i < NumberOfPresets; ++i)
  {
    names += (i ? ", " : "") + std::string(Presets[i].Name);
  }
  return names;
}

double vtkMGMPresets::ParticleSpacing(vtkPointSet* particles)
{
  if (!particles || particles->GetNumberOfPoints() < 2)
  {
    return 0.0;
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(particles);
  locator->BuildLocator();
  vtkNew<vtkIdList> nearest;
  std::vector<double> distances;
  for (vtkIdType i = 0; i < particles->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    particles->GetPoint(i, x);
    locator->FindClosestNPoints(2, x, nearest);
    for (vtkIdType k = 0; k < nearest->GetNumberOfIds(); ++k)
    {
      if (nearest->GetId(k) != i)
      {
        particles->GetPoint(nearest->GetId(k), y);
        distances.push_back(std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
        break;
      }
    }
  }
  if (distances.empty())
  {
    return 0.0;
  }
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  return distances[distances.size() / 2];
}

std::string vtkMGMPresets::Apply(const char* name,
  double spacing,
  int numberOfParticles,
  vtkMGMFlood* flood,
  vtkMGMFilter* filter,
  vtkMGMMotionMap* motion,
  vtkMGMTear* tear)
{
  const Preset* p = At(FindPreset(name));
  if (!p)
  {
    return "there is no preset named '" + std::string(name ? name : "") +
           "'; the presets are: " + GetNames() + ".";
  }
  const bool measures = p->Radius > 0 || p->Width > 0;
  if (measures && !(spacing > 0))
  {
    return "the preset " + std::string(p->Name) +
           " measures distances in particle spacings, and the spacing given is " +
           std::to_string(spacing) +
           ": give the particles' spacing at rest (vtkMGMPresets::ParticleSpacing), from "
           "at least two distinct particles.";
  }
  auto most = [numberOfParticles](int count)
  { return numberOfParticles > 0 ? std::min(count, numberOfParticles) : count; };
  if (flood)
  {
    flood->SetMetric(p->Metric);
    flood->SetNodeDimension(0);
    flood->SetArcDimension(1);
    flood->SetMaximumNumberOfParticles(most(p->K));
    flood->SetCutoff(-1.0); // no cut-off: every vertex gets its K best
  }
  if (filter)
  {
    filter->SetMode(p->Mode);
    if (p->Count > 0)
    {
      filter->SetCount(most(p->Count));
    }
    // a vertex the rule leaves without a particle (none within the radius, none inside
    // its volumes) takes its nearest one: every vertex moves
    filter->SetUnreachedToNearestParticle();
    if (p->Radius > 0)
    {
      filter->SetRelativeInterval(false);
      filter->SetInterval(0.0, p->Radius * spacing);
    }
    else if (p->Mode == vtkMGMFilter::AT_LEAST)
    {
      filter->SetRelativeInterval(true);
      filter->SetInterval(0.0, 0.0);
    }
  }
  if (motion)
  {
    motion->SetMethod(p->Method);
    motion->SetReferenceToInitial();
    if (p->Method == vtkMGMMotionMap::SHAPE_MATCHING)
    {
      motion->SetShapeMatchingModeToRigid();
    }
    if (p->Method == vtkMGMMotionMap::RBF)
    {
      motion->SetPolynomialTerm(true);
    }
    if (p->Function == Kernel::Gaussian)
    {
      vtkNew<vtkMGMGaussianKernel> kernel;
      kernel->SetShapeParameter(1.0 / (p->Width * spacing));
      motion->SetKernel(kernel);
    }
    else if (p->Function == Kernel::ThinPlate)
    {
      vtkNew<vtkMGMThinPlateSplineKernel> kernel;
      motion->SetKernel(kernel);
    }
  }
  if (tear)
  {
    tear->SetParticleEvents(p->Tears);
    tear->SetBrokenLinkEvents(p->Tears);
    tear->SetEdgeEvents(false);
  }
  return std::string();
}

void vtkMGMPresets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int i = 0; i < NumberOfPresets; ++i)
  {
    os << indent << Presets[i].Name << ": " << Presets[i].Classification << "\n";
  }
}
