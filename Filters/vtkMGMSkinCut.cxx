// SPDX-License-Identifier: GPL-3.0-or-later
// vtkMGMSkin's cut (MGMSkinCut.h): the skin polygons across a crack cut along it, the
// rims capped, the cut skin's points bound in their own fragments.
#include "vtkMGMSkinState.h"

#include "MGMSkinCut.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkContourTriangulator.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <array>
#include <cmath>

using namespace mgm::vtk::skin;

namespace
{
/// The binding of a point at rest `x` to the cell `c` of `rest` (inside: its weights;
/// outside: the nearest point's, with the offset), appended to `binding`.
void BindTo(vtkUnstructuredGrid* rest,
  vtkIdType c,
  const double x[3],
  const std::vector<std::int64_t>& cellOffsets,
  const std::vector<std::int64_t>& cellPoints,
  const std::vector<double>& restPoints,
  vtkGenericCell* cell,
  mgm::SkinBinding& binding)
{
  rest->GetCell(c, cell);
  std::vector<double> weights(static_cast<std::size_t>(cell->GetNumberOfPoints()));
  const double none[3] = { 0.0, 0.0, 0.0 };
  if (cell->GetCellType() == VTK_POLYHEDRON || cell->GetCellType() == VTK_TETRA)
  {
    PolyhedronWeights(cell, x, restPoints, weights.data());
    binding.Add(
      mgm::SkinKind::Inside, c, &cellPoints[cellOffsets[c]], weights.data(), weights.size(), none);
    return;
  }
  double closest[3], pcoords[3], dist2 = 0.0;
  int subId = 0;
  const int inside = cell->EvaluatePosition(x, closest, subId, pcoords, dist2, weights.data());
  double at[3] = { x[0], x[1], x[2] }, offset[3] = { 0.0, 0.0, 0.0 };
  if (inside != 1)
  {
    std::copy(closest, closest + 3, at);
    cell->EvaluatePosition(at, closest, subId, pcoords, dist2, weights.data());
    for (int k = 0; k < 3; ++k)
    {
      offset[k] = x[k] - at[k];
    }
  }
  binding.Add(inside == 1 ? mgm::SkinKind::Inside : mgm::SkinKind::Projected,
    c,
    &cellPoints[cellOffsets[c]],
    weights.data(),
    weights.size(),
    offset);
}

/// The cell of `rest` (a volumetric one) holding x, else the nearest.
vtkIdType CellAt(vtkStaticCellLocator* locator,
  vtkUnstructuredGrid* rest,
  const double* x,
  vtkGenericCell* cell,
  std::vector<double>& weights)
{
  double at[3] = { x[0], x[1], x[2] }, pcoords[3], closest[3], dist2;
  int subId = 0;
  vtkIdType c = locator->FindCell(at, 0.0, cell, subId, pcoords, weights.data());
  if (c < 0 || vtkCellTypes::GetDimension(rest->GetCellType(c)) != 3)
  {
    locator->FindClosestPoint(at, closest, cell, c, subId, dist2);
  }
  return c;
}

/// Texture coordinates for a cap (points `loop` at `rest`): the rim's plane, in units of
/// its extent, centred on 0.5; and the plane's normal (Newell's, by the loop's order).
void CapFrame(const std::vector<std::int64_t>& loop,
  const std::vector<double>& rest,
  std::vector<double>& uv,
  double normal[3])
{
  double centre[3] = { 0, 0, 0 };
  normal[0] = normal[1] = normal[2] = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const double* a = &rest[3 * loop[i]];
    const double* b = &rest[3 * loop[(i + 1) % loop.size()]];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
    for (int k = 0; k < 3; ++k)
    {
      centre[k] += a[k] / static_cast<double>(loop.size());
    }
  }
  const double length =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  for (int k = 0; k < 3 && length > 0.0; ++k)
  {
    normal[k] /= length;
  }
  // two directions in the plane
  double e1[3] = { 1.0, 0.0, 0.0 };
  if (std::fabs(normal[0]) > 0.9)
  {
    e1[0] = 0.0;
    e1[1] = 1.0;
  }
  const double along = e1[0] * normal[0] + e1[1] * normal[1] + e1[2] * normal[2];
  for (int k = 0; k < 3; ++k)
  {
    e1[k] -= along * normal[k];
  }
  const double n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& e : e1)
  {
    e /= n1;
  }
  const double e2[3] = { normal[1] * e1[2] - normal[2] * e1[1],
    normal[2] * e1[0] - normal[0] * e1[2],
    normal[0] * e1[1] - normal[1] * e1[0] };
  double extent = 0.0;
  for (std::int64_t p : loop)
  {
    for (int k = 0; k < 3; ++k)
    {
      extent = std::max(extent, std::fabs(rest[3 * p + k] - centre[k]));
    }
  }
  extent = extent > 0.0 ? 2.0 * extent : 1.0;
  uv.clear();
  for (std::int64_t p : loop)
  {
    const double* x = &rest[3 * p];
    double u = 0.5, v = 0.5;
    for (int k = 0; k < 3; ++k)
    {
      u += (x[k] - centre[k]) * e1[k] / extent;
      v += (x[k] - centre[k]) * e2[k] / extent;
    }
    uv.insert(uv.end(), { u, v });
  }
}
/// The surface's own points' data into `out` (an array at a time), with room for `room`
/// points (those the cut adds; a cap's centre copies a point in place).
void CopySurfacePoints(vtkPointData* inPD, vtkPointData* outPD, vtkIdType n, vtkIdType room)
{
  outPD->CopyAllocate(inPD, room);
  for (int a = 0; a < outPD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* to = outPD->GetAbstractArray(a);
    vtkAbstractArray* from = to->GetName() ? inPD->GetAbstractArray(to->GetName()) : nullptr;
    if (from)
    {
      to->InsertTuples(0, n, 0, from);
    }
    else
    {
      for (vtkIdType v = 0; v < n; ++v) // (an array without a name: by the attribute copy)
      {
        outPD->CopyData(inPD, v, v);
      }
      break;
    }
  }
}

/// The surface's polygons as CSR (64 bits).
void PolygonsOf(vtkPolyData* surface,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& polygons)
{
  vtkCellArray* polys = surface->GetPolys();
  offsets.assign(1, 0);
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    polygons.insert(polygons.end(), ids, ids + count);
    offsets.push_back(static_cast<std::int64_t>(polygons.size()));
  }
}

/// A point the cut adds, at rest on its edge, its point data interpolated there.
std::array<double, 3> PlaceCutPoint(vtkPointData* in,
  vtkPointData* out,
  vtkIdType id,
  const mgm::SkinCutPoint& a,
  const std::vector<double>& restSkin)
{
  out->InterpolateEdge(in, id, a.A, a.B, a.T);
  std::array<double, 3> x;
  for (int k = 0; k < 3; ++k)
  {
    x[k] = restSkin[3 * a.A + k] + a.T * (restSkin[3 * a.B + k] - restSkin[3 * a.A + k]);
  }
  return x;
}

/// The cut skin in the making: its caps added one rim at a time.
struct CutSurfaceBuilder
{
  vtkPointData* In;
  vtkPointData* Out;
  const mgm::SkinCut& Cut;
  vtkIdType N;    ///< the surface's own points
  vtkIdType Next; ///< the next point to add
  std::vector<double>& SkinRest;
  mgm::SkinBinding& Resolved;
  const std::vector<double>& RestSkin;
  vtkDataArray* UVs;
  vtkDataArray* Normals;
  std::vector<std::int64_t> PolygonOffsets, PolygonPoints, Parent;
  std::vector<unsigned char> Material;
  std::vector<std::int64_t> PointOf; ///< MGM_SkinPointId: a cap's copy of a rim point, that point

  std::array<double, 3> Place(vtkIdType id, const mgm::SkinCutPoint& a)
  {
    return PlaceCutPoint(this->In, this->Out, id, a, this->RestSkin);
  }

  /// The cap of rim r: its points again (their own texture coordinates and normal), bound
  /// as the points they copy, triangulated at rest.
  void AddCap(std::size_t r)
  {
    const std::vector<std::int64_t>& rim = this->Cut.Rims[r];
    std::vector<double> uv;
    double normal[3];
    CapFrame(rim, this->SkinRest, uv, normal);
    vtkNew<vtkIdList> loop;
    for (std::size_t i = 0; i < rim.size(); ++i, ++this->Next)
    {
      const std::int64_t from = rim[i];
      if (from < this->N)
      {
        this->Out->CopyData(this->In, from, this->Next);
      }
      else
      {
        this->Place(this->Next, this->Cut.Added[from - this->N]);
      }
      if (this->UVs && this->UVs->GetNumberOfComponents() >= 2)
      {
        this->UVs->SetComponent(this->Next, 0, uv[2 * i]);
        this->UVs->SetComponent(this->Next, 1, uv[2 * i + 1]);
      }
      if (this->Normals && this->Normals->GetNumberOfComponents() == 3)
      {
        this->Normals->SetTuple(this->Next, normal);
      }
      this->SkinRest.insert(
        this->SkinRest.end(), &this->SkinRest[3 * from], &this->SkinRest[3 * from] + 3);
      const std::int64_t b = this->Resolved.Offsets[from], e = this->Resolved.Offsets[from + 1];
      this->Resolved.Add(this->Resolved.Kind[from],
        this->Resolved.Cell[from],
        this->Resolved.Points.data() + b,
        this->Resolved.Weights.data() + b,
        static_cast<std::size_t>(e - b),
        &this->Resolved.Offset[3 * from]);
      loop->InsertNextId(this->Next);
      this->PointOf.push_back(from);
    }
    // triangulated in the rim's plane, every rim point kept (CGAL); a rim that crosses
    // itself in its plane (a fold of a few 1e-9 where the crack meets a skin corner) is a
    // fan around its centre, which moves as the mean of the rim's points
    std::vector<std::int64_t> corners = mgm::TriangulateRim(uv);
    if (corners.empty())
    {
      const vtkIdType centre = this->Next++;
      this->PointOf.push_back(centre);
      std::vector<std::int64_t> members(static_cast<std::size_t>(loop->GetNumberOfIds()));
      for (vtkIdType i = 0; i < loop->GetNumberOfIds(); ++i)
      {
        members[i] = loop->GetId(i);
      }
      this->Resolved.AddMean(members);
      std::array<double, 3> mean{ 0.0, 0.0, 0.0 };
      for (vtkIdType i = 0; i < loop->GetNumberOfIds(); ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          mean[k] +=
            this->SkinRest[3 * loop->GetId(i) + k] / static_cast<double>(loop->GetNumberOfIds());
        }
      }
      this->SkinRest.insert(this->SkinRest.end(), mean.begin(), mean.end());
      this->Out->CopyData(this->Out, loop->GetId(0), centre);
      if (this->UVs && this->UVs->GetNumberOfComponents() >= 2)
      {
        this->UVs->SetComponent(centre, 0, 0.5);
        this->UVs->SetComponent(centre, 1, 0.5);
      }
      if (this->Normals && this->Normals->GetNumberOfComponents() == 3)
      {
        this->Normals->SetTuple(centre, normal);
      }
      const vtkIdType m = loop->GetNumberOfIds();
      loop->InsertNextId(centre);
      for (vtkIdType i = 0; i < m; ++i)
      {
        corners.insert(corners.end(), { i, (i + 1) % m, m });
      }
    }
    for (std::size_t k = 0; k + 2 < corners.size(); k += 3)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->PolygonPoints.push_back(loop->GetId(corners[k + c]));
      }
      this->PolygonOffsets.push_back(static_cast<std::int64_t>(this->PolygonPoints.size()));
      this->Parent.push_back(this->Cut.RimPolygon[r]);
      this->Material.push_back(1);
    }
  }
};
/// The cut skin's polygons (as arrays: 64-bit ids as they are) and their cell data: each
/// one's input polygon's (a cap's: a polygon beside its rim), and MGM_SkinMaterial.
void SetPolygons(const CutSurfaceBuilder& builder, vtkPolyData* surface, vtkPolyData* out)
{
  const std::vector<std::int64_t>& parent = builder.Parent;
  const std::vector<unsigned char>& material = builder.Material;
  const std::vector<std::int64_t>& polygonOffsets = builder.PolygonOffsets;
  const std::vector<std::int64_t>& polygonPoints = builder.PolygonPoints;
  vtkCellData* inCD = surface->GetCellData();
  vtkCellData* outCD = out->GetCellData();
  const vtkIdType verts = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  outCD->CopyAllocate(inCD, static_cast<vtkIdType>(parent.size()));
  for (std::size_t c = 0; c < parent.size(); ++c)
  {
    outCD->CopyData(inCD, verts + parent[c], static_cast<vtkIdType>(c));
  }
  vtkNew<vtkUnsignedCharArray> materials;
  materials->SetName("MGM_SkinMaterial");
  materials->SetNumberOfTuples(static_cast<vtkIdType>(material.size()));
  std::copy(material.begin(), material.end(), materials->GetPointer(0));
  outCD->AddArray(materials);
  out->SetPolys(CellArrayOf(polygonOffsets, polygonPoints));
}
} // namespace

void vtkMGMSkin::BindCutPoints(const mgm::SkinCut& cut,
  vtkUnstructuredGrid* rest,
  vtkStaticCellLocator* locator,
  vtkPointData* inPD,
  vtkPointData* outPD)
{
  State& s = *this->Bound;
  const auto n = static_cast<vtkIdType>(s.Kind.size());
  vtkNew<vtkGenericCell> cell;
  std::vector<double> weights(static_cast<std::size_t>(std::max(1, rest->GetMaxCellSize())));
  for (std::size_t k = 0; k < cut.Added.size(); ++k)
  {
    const mgm::SkinCutPoint& a = cut.Added[k];
    const auto x = PlaceCutPoint(inPD, outPD, n + static_cast<vtkIdType>(k), a, s.RestSkin);
    s.SkinRest.insert(s.SkinRest.end(), x.begin(), x.end());
    // bound to the cell of its side that holds the point where its side was found
    double probe[3];
    for (int c = 0; c < 3; ++c)
    {
      probe[c] =
        s.RestSkin[3 * a.A + c] + a.Locate * (s.RestSkin[3 * a.B + c] - s.RestSkin[3 * a.A + c]);
    }
    BindTo(rest,
      CellAt(locator, rest, probe, cell, weights),
      x.data(),
      s.CellOffsets,
      s.CellPoints,
      s.RestPoints,
      cell,
      s.Resolved);
  }
}

void vtkMGMSkin::Cut(vtkPolyData* surface, vtkUnstructuredGrid* rest, vtkUnstructuredGrid* mesh)
{
  State& s = *this->Bound;
  s.CutSurface = nullptr;
  s.SkinRest = s.RestSkin;
  s.SkinNormals = s.RestNormals;
  s.Spanning = 0;
  s.PointIds = PointIdArray(Identity(s.Kind.size()));
  auto* fragments =
    vtkIdTypeArray::SafeDownCast(mesh->GetCellData()->GetArray(mgm::vtk::FragmentName));
  if (!fragments || fragments->GetNumberOfTuples() != mesh->GetNumberOfCells() ||
      fragments->GetRange()[1] < 1 || surface->GetNumberOfPolys() == 0)
  {
    return; // one piece: nothing to cut
  }
  const auto n = static_cast<std::int64_t>(s.Kind.size());
  std::vector<std::int64_t> fragment(static_cast<std::size_t>(n), -1);
  for (std::int64_t v = 0; v < n; ++v)
  {
    fragment[v] = s.Resolved.Cell[v] >= 0 ? fragments->GetValue(s.Resolved.Cell[v]) : -1;
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(rest);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  std::vector<double> weights(static_cast<std::size_t>(std::max(1, rest->GetMaxCellSize())));
  const auto fragmentAt = [&](const double* x) -> std::int64_t
  {
    const vtkIdType c = CellAt(locator, rest, x, cell, weights);
    return c >= 0 ? fragments->GetValue(c) : -1;
  };
  std::vector<std::int64_t> offsets, polygons;
  PolygonsOf(surface, offsets, polygons);
  const mgm::SkinCut cut = mgm::CutAlongCracks(offsets.data(),
    polygons.data(),
    offsets.size() - 1,
    s.RestSkin.data(),
    static_cast<std::size_t>(n),
    fragment,
    fragmentAt);
  s.Spanning = cut.Spanning;
  if (cut.Added.empty())
  {
    return;
  }
  // the added points: at rest on their edge, bound in their own fragment, every point array
  // interpolated; then the caps' copies of their rims' points
  vtkPointData* inPD = surface->GetPointData();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkPointData* outPD = out->GetPointData();
  std::size_t room = static_cast<std::size_t>(n) + cut.Added.size() + cut.Rims.size();
  for (const auto& rim : cut.Rims)
  {
    room += rim.size(); // (the caps' copies of their rims' points)
  }
  CopySurfacePoints(inPD, outPD, n, static_cast<vtkIdType>(room));
  this->BindCutPoints(cut, rest, locator, inPD, outPD);
  // the caps: each rim's points again (their own texture coordinates and normal), bound as
  // the points they copy, triangulated at rest
  CutSurfaceBuilder builder{ inPD,
    outPD,
    cut,
    n,
    n + static_cast<vtkIdType>(cut.Added.size()),
    s.SkinRest,
    s.Resolved,
    s.RestSkin,
    outPD->GetTCoords(),
    outPD->GetNormals() };
  builder.PolygonOffsets = cut.Offsets;
  builder.PolygonPoints = cut.Points;
  builder.Parent = cut.Parent;
  builder.Material.assign(cut.Parent.size(), 0);
  builder.PointOf = Identity(static_cast<std::size_t>(n) + cut.Added.size());
  for (std::size_t r = 0; r < cut.Rims.size(); ++r)
  {
    builder.AddCap(r);
  }
  vtkDataArray* normals = builder.Normals;
  const vtkIdType next = builder.Next;
  SetPolygons(builder, surface, out);
  // every point's kind, its rest normal
  const vtkIdType total = next;
  s.KindArray = KindArray(s.Resolved.Kind, total);
  s.PointIds = PointIdArray(builder.PointOf);
  if (normals && normals->GetNumberOfComponents() == 3)
  {
    mgm::vtk::CopyTuples3(normals, total, s.SkinNormals);
  }
  mgm::IndexCellsOfVertices(
    s.Resolved.Cell, static_cast<std::size_t>(n), s.Cells, s.GradientOfVertex);
  s.RestFrames.clear(); // (more cells)
  s.CutSurface = out;
}
