// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMSkin.h"

#include "MGMError.h"
#include "MGMSkin.h"
#include "MGMSkinCut.h"
#include "MGMValidation.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkContourTriangulator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkMGMSkin);

/// What the skin keeps between frames: the binding at rest, and its resolution against
/// the mesh's current cells (found again only when tears change them).
struct vtkMGMSkin::State
{
  // the binding at rest, per skin vertex
  vtkPolyData* Surface = nullptr;
  vtkMTimeType SurfaceTime = 0;
  std::array<double, 6> RestBounds{};
  std::vector<double> RestSkin, RestNormals;
  std::vector<mgm::SkinKind> Kind;
  std::vector<std::int64_t> Source; ///< the source cell bound to (-1: static)
  vtkSmartPointer<vtkUnsignedCharArray> KindArray;
  vtkSmartPointer<vtkUnsignedCharArray> Material; ///< MGM_SkinMaterial of the uncut skin: 0
  // the mesh's cells when the binding was last resolved
  std::array<long long, 3> Topology{ -1, -1, -1 };
  std::vector<double> RestPoints;
  std::vector<std::int64_t> CellOffsets, CellPoints;
  mgm::SkinBinding Resolved;
  std::vector<std::int64_t> Cells, GradientOfVertex;
  std::vector<double> Gradients, Moved;
  std::vector<double> PreviousRestPoints; ///< the rest points of the cells Resolved names
  // the skin after the cuts (null while nothing is cut): its polygons, point and cell data
  vtkSmartPointer<vtkPolyData> CutSurface;
  std::vector<double> SkinRest, SkinNormals; ///< RestSkin, RestNormals and the cut's points
  std::size_t Spanning = 0;
};

namespace
{
/// The cells' points as CSR (64 bits).
void CellsOf(vtkUnstructuredGrid* mesh,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& points)
{
  vtkCellArray* cells = mesh->GetCells();
  const vtkIdType n = cells ? cells->GetNumberOfCells() : 0;
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  points.clear();
  for (vtkIdType c = 0; c < n; ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, count, ids);
    points.insert(points.end(), ids, ids + count);
    offsets[c + 1] = static_cast<std::int64_t>(points.size());
  }
}

/// The cell each cell of `mesh` comes from (MGM_SourceCellId after a tear; else itself).
std::vector<std::int64_t> SourceCells(vtkUnstructuredGrid* mesh)
{
  const vtkIdType n = mesh->GetNumberOfCells();
  std::vector<std::int64_t> source(static_cast<std::size_t>(n));
  auto* ids =
    vtkIdTypeArray::SafeDownCast(mesh->GetCellData()->GetArray(mgm::vtk::SourceCellIdName));
  for (vtkIdType c = 0; c < n; ++c)
  {
    source[c] = ids && ids->GetNumberOfTuples() == n ? ids->GetValue(c) : c;
  }
  return source;
}

/**
 * The weights, in the order of `cell`'s points, of `x` in the tetrahedron of the cell's
 * triangulation whose smallest barycentric coordinate is the largest (the one holding x,
 * or the nearest to holding it; a tetrahedron's own barycentric coordinates, extrapolated
 * outside it: exact for an affine motion, no offset needed); `rest` holds the mesh's
 * points at rest.
 */
void PolyhedronWeights(vtkGenericCell* cell,
  const double x[3],
  const std::vector<double>& rest,
  double* weights)
{
  if (cell->GetCellType() == VTK_TETRA) // (one tetrahedron: the same weights as the star search)
  {
    const vtkIdType* v = cell->GetPointIds()->GetPointer(0);
    if (mgm::BarycentricWeights(
          &rest[3 * v[0]], &rest[3 * v[1]], &rest[3 * v[2]], &rest[3 * v[3]], x, weights))
    {
      return;
    }
  }
  vtkNew<vtkIdList> tetrahedra;
  vtkNew<vtkPoints> unused;
  cell->Triangulate(0, tetrahedra, unused);
  const vtkIdType count = cell->GetNumberOfPoints();
  std::fill(weights, weights + count, 0.0);
  double best = -std::numeric_limits<double>::infinity(), bestWeights[4] = { 0, 0, 0, 0 };
  vtkIdType bestIds[4] = { -1, -1, -1, -1 };
  for (vtkIdType t = 0; t + 3 < tetrahedra->GetNumberOfIds(); t += 4)
  {
    double w[4];
    if (!mgm::BarycentricWeights(&rest[3 * tetrahedra->GetId(t)],
          &rest[3 * tetrahedra->GetId(t + 1)],
          &rest[3 * tetrahedra->GetId(t + 2)],
          &rest[3 * tetrahedra->GetId(t + 3)],
          x,
          w))
    {
      continue;
    }
    const double smallest = *std::min_element(w, w + 4);
    if (smallest > best)
    {
      best = smallest;
      std::copy(w, w + 4, bestWeights);
      for (int k = 0; k < 4; ++k)
      {
        bestIds[k] = tetrahedra->GetId(t + k);
      }
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    for (vtkIdType i = 0; bestIds[k] >= 0 && i < count; ++i)
    {
      if (cell->GetPointId(i) == bestIds[k])
      {
        weights[i] += bestWeights[k];
        break;
      }
    }
  }
}

/// True when every cell of `mesh` is a tetrahedron.
bool TetrahedraOnly(vtkUnstructuredGrid* mesh)
{
  vtkUnsignedCharArray* types = mesh->GetCellTypesArray();
  if (!types)
  {
    return false;
  }
  const unsigned char* type = types->GetPointer(0);
  return std::all_of(
    type, type + types->GetNumberOfTuples(), [](unsigned char t) { return t == VTK_TETRA; });
}

/// A copy of `mesh` whose points are at rest (its points less MGM_Displacement).
vtkSmartPointer<vtkUnstructuredGrid> RestMesh(vtkUnstructuredGrid* mesh, std::vector<double>& rest)
{
  mgm::vtk::CopyPoints(mesh->GetPoints(), rest);
  vtkDataArray* displacement = mesh->GetPointData()->GetArray(mgm::vtk::DisplacementName);
  if (displacement && displacement->GetNumberOfComponents() == 3 &&
      displacement->GetNumberOfTuples() == mesh->GetNumberOfPoints())
  {
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        rest[3 * p + k] -= displacement->GetComponent(p, k);
      }
    }
  }
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(mesh->GetNumberOfPoints());
  std::copy(rest.begin(), rest.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  copy->CopyStructure(mesh);
  copy->SetPoints(points);
  return copy;
}
} // namespace

vtkMGMSkin::vtkMGMSkin()
  : Bound(new State)
{
  this->SetNumberOfInputPorts(2);
}

vtkMGMSkin::~vtkMGMSkin() = default;

vtkExecutive* vtkMGMSkin::CreateDefaultExecutive()
{
  return vtkMGMExecutive::New();
}

int vtkMGMSkin::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkMGMSkin::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // the mesh's time steps: the surface is at rest
  mgm::vtk::CopyTimeSteps(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  return 1;
}

int vtkMGMSkin::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector*)
{
  inputVector[1]->GetInformationObject(0)->Remove(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  return 1;
}

int vtkMGMSkin::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    const mgm::vtk::ThreadScope threads(this->NumberOfThreads);
    // a mesh split over processes: the skin is the first process's, on the pieces gathered
    // there (the others' outputs are empty), so it equals one process's
    vtkSmartPointer<vtkUnstructuredGrid> whole;
    if (vtkMultiProcessController* controller =
          mgm::vtk::PiecesController(outputVector->GetInformationObject(0)))
    {
      try
      {
        whole = mgm::vtk::GatherOnFirst(controller, mesh);
      }
      catch (const mgm::vtk::PiecesFailure& failure)
      {
        throw mgm::Error(failure.what());
      }
      if (controller->GetLocalProcessId() != 0)
      {
        output->Initialize();
        return 1;
      }
      mesh = whole;
    }
    if (!surface || surface->GetNumberOfPoints() == 0)
    {
      throw mgm::Error("no render surface on port 1: connect a vtkPolyData of polygons (an "
                       "OBJ, PLY, STL or glTF asset read by VTK) with SetSurfaceConnection.");
    }
    if (!mesh || mesh->GetNumberOfCells() == 0 || mesh->GetNumberOfPoints() == 0)
    {
      throw mgm::Error("the mesh on port 0 has no cells: connect the output of MGM Motion Map, "
                       "MGM Tear or MGM Mapping.");
    }
    State& s = *this->Bound;
    vtkDataArray* events = mesh->GetFieldData()->GetArray("MGM_TearEvents");
    const std::array<long long, 3> topology{
      mesh->GetNumberOfCells(), mesh->GetNumberOfPoints(), events ? events->GetNumberOfTuples() : 0
    };
    // the rest mesh, when the cells may have changed (a tear), and the binding again when
    // the surface or the mesh at rest changed
    vtkSmartPointer<vtkUnstructuredGrid> rest;
    if (topology != s.Topology)
    {
      std::swap(s.PreviousRestPoints, s.RestPoints); // (what Resolve reuses the binding from)
      rest = RestMesh(mesh, s.RestPoints);
    }
    const bool surfaceChanged = s.Surface != surface || s.SurfaceTime != surface->GetMTime();
    if (surfaceChanged ||
        (rest && !std::equal(s.RestBounds.begin(), s.RestBounds.end(), rest->GetBounds())))
    {
      rest = rest ? rest : RestMesh(mesh, s.RestPoints);
      this->Bind(surface, rest, mesh); // (bound to the cells as they are)
      this->Cut(surface, rest, mesh);
      s.Topology = topology;
    }
    else if (topology != s.Topology)
    {
      this->Resolve(rest, mesh);
      this->Cut(surface, rest, mesh);
      s.Topology = topology;
    }
    this->Evaluate(mesh, surface, output);
  }
  catch (const mgm::Error& e)
  {
    vtkErrorMacro("MGM Skin: " << e.what());
    output->Initialize();
    this->Bound.reset(new State);
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("MGM Skin: out of memory; give a coarser surface.");
    output->Initialize();
    this->Bound.reset(new State);
    return 0;
  }
  return 1;
}

/// The binding of every vertex from the cell `chosen` for it (-1: static), its weights
/// (`width` per vertex, in the order of the cell's points) and its offset.
void vtkMGMSkin::Assemble(const std::vector<std::int64_t>& chosen,
  const std::vector<double>& weights,
  const std::vector<double>& offsets,
  int width)
{
  State& s = *this->Bound;
  const auto n = static_cast<std::int64_t>(chosen.size());
  s.Resolved = mgm::SkinBinding();
  s.Cells.clear();
  s.GradientOfVertex.assign(static_cast<std::size_t>(n), -1);
  std::unordered_map<std::int64_t, std::int64_t> gradientOfCell;
  for (std::int64_t v = 0; v < n; ++v)
  {
    const std::int64_t c = chosen[v];
    const std::int64_t count = c < 0 ? 0 : s.CellOffsets[c + 1] - s.CellOffsets[c];
    s.Resolved.Add(s.Kind[v],
      c,
      c < 0 ? nullptr : &s.CellPoints[s.CellOffsets[c]],
      &weights[v * width],
      static_cast<std::size_t>(count),
      &offsets[3 * v]);
    if (c >= 0)
    {
      const auto found = gradientOfCell.emplace(c, static_cast<std::int64_t>(s.Cells.size()));
      if (found.second)
      {
        s.Cells.push_back(c);
      }
      s.GradientOfVertex[v] = found.first->second;
    }
  }
}

void vtkMGMSkin::Bind(vtkPolyData* surface, vtkUnstructuredGrid* rest, vtkUnstructuredGrid* mesh)
{
  State& s = *this->Bound;
  s.Surface = surface;
  s.SurfaceTime = surface->GetMTime();
  std::copy_n(rest->GetBounds(), 6, s.RestBounds.begin());
  mgm::vtk::CopyPoints(surface->GetPoints(), s.RestSkin);
  const std::string bad = mgm::CheckCoordinates(s.RestSkin.data(),
    s.RestSkin.size() / 3,
    [](std::size_t i) { return "the surface's point " + std::to_string(i); });
  if (!bad.empty())
  {
    throw mgm::Error(bad);
  }
  s.RestNormals.clear();
  if (vtkDataArray* normals = surface->GetPointData()->GetNormals())
  {
    s.RestNormals.resize(3 * static_cast<std::size_t>(surface->GetNumberOfPoints()));
    for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
    {
      normals->GetTuple(p, &s.RestNormals[3 * p]);
    }
  }
  const double* b = s.RestBounds.data();
  const double diagonal = std::hypot(b[1] - b[0], b[3] - b[2], b[5] - b[4]);
  const double radius = this->SearchRadius >= 0.0 ? this->SearchRadius : 0.02 * diagonal;
  const double touching = 1e-9 * diagonal;
  const std::vector<std::int64_t> source = SourceCells(mesh);
  const auto n = static_cast<std::int64_t>(s.RestSkin.size() / 3);
  s.Kind.assign(static_cast<std::size_t>(n), mgm::SkinKind::Orphan);
  s.Source.assign(static_cast<std::size_t>(n), -1);
  const int width = std::max(1, rest->GetMaxCellSize());
  // the binding against the cells as they are (the search gives each vertex's cell and
  // weights: no second pass)
  std::vector<std::int64_t> chosen(static_cast<std::size_t>(n), -1);
  std::vector<double> weights(static_cast<std::size_t>(n * width), 0.0), offsets(3 * n, 0.0);
  CellsOf(mesh, s.CellOffsets, s.CellPoints);
  if (TetrahedraOnly(rest))
  {
    // tetrahedra: each vertex in the star of its nearest mesh point (a point locator, in
    // parallel), the cell locator only for those that are in none
    vtkNew<vtkStaticPointLocator> nearest;
    nearest->SetDataSet(rest);
    nearest->BuildLocator();
    std::vector<std::int64_t> near(static_cast<std::size_t>(n)), found(static_cast<std::size_t>(n));
    std::vector<double> barycentric(4 * static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
    for (std::int64_t v = 0; v < n; ++v)
    {
      near[v] = nearest->FindClosestPoint(&s.RestSkin[3 * v]);
    }
    mgm::LocateInTetrahedra(s.CellOffsets.data(),
      s.CellPoints.data(),
      s.CellOffsets.size() - 1,
      s.RestPoints.data(),
      s.RestPoints.size() / 3,
      s.RestSkin.data(),
      near.data(),
      static_cast<std::size_t>(n),
      found.data(),
      barycentric.data());
    for (std::int64_t v = 0; v < n; ++v)
    {
      if (found[v] >= 0)
      {
        s.Kind[v] = mgm::SkinKind::Inside;
        s.Source[v] = source[found[v]];
        chosen[v] = found[v];
        std::copy_n(&barycentric[4 * v], 4, &weights[v * width]);
      }
    }
  }
  const bool searchAll = std::find(chosen.begin(), chosen.end(), std::int64_t(-1)) != chosen.end();
  vtkNew<vtkStaticCellLocator> locator; // (built only for vertices not found yet)
  if (searchAll)
  {
    locator->SetDataSet(rest);
    locator->BuildLocator();
  }
  // inside a volumetric cell (thread-safe searches, a cell per thread)
#pragma omp parallel if (searchAll)
  {
    vtkNew<vtkGenericCell> cell;
#pragma omp for schedule(dynamic, 1024)
    for (std::int64_t v = 0; v < n; ++v)
    {
      if (!searchAll || chosen[v] >= 0)
      {
        continue;
      }
      double x[3] = { s.RestSkin[3 * v], s.RestSkin[3 * v + 1], s.RestSkin[3 * v + 2] };
      double pcoords[3];
      int subId = 0;
      const vtkIdType c = locator->FindCell(x, 0.0, cell, subId, pcoords, &weights[v * width]);
      if (c >= 0 && vtkCellTypes::GetDimension(rest->GetCellType(c)) == 3)
      {
        s.Kind[v] = mgm::SkinKind::Inside;
        s.Source[v] = source[c];
        chosen[v] = c;
        if (rest->GetCellType(c) == VTK_POLYHEDRON || rest->GetCellType(c) == VTK_TETRA)
        {
          rest->GetCell(c, cell);
          PolyhedronWeights(cell, x, s.RestPoints, &weights[v * width]);
        }
      }
    }
  }
  // the vertex's weights at `closest` in cell c, and the offset to it (a polyhedron: the
  // vertex's own barycentric weights, extrapolated)
  auto bindOutside = [&](std::int64_t v, vtkIdType c, const double* closest, vtkGenericCell* cell)
  {
    const double* x = &s.RestSkin[3 * v];
    chosen[v] = c;
    rest->GetCell(c, cell);
    if (cell->GetCellType() == VTK_POLYHEDRON || cell->GetCellType() == VTK_TETRA)
    {
      PolyhedronWeights(cell, x, s.RestPoints, &weights[v * width]);
      return;
    }
    double at[3] = { closest[0], closest[1], closest[2] }, near[3], pcoords[3], dist2;
    int subId = 0;
    cell->EvaluatePosition(at, near, subId, pcoords, dist2, &weights[v * width]);
    for (int k = 0; k < 3; ++k)
    {
      offsets[3 * v + k] = x[k] - at[k];
    }
  };
  // outside: the nearest cell within the radius, else an orphan
  vtkNew<vtkGenericCell> cell;
  vtkIdType orphans = 0, firstOrphan = -1, projected = 0;
  for (std::int64_t v = 0; v < n; ++v)
  {
    if (s.Kind[v] == mgm::SkinKind::Inside)
    {
      continue;
    }
    double x[3] = { s.RestSkin[3 * v], s.RestSkin[3 * v + 1], s.RestSkin[3 * v + 2] };
    double closest[3], dist2 = 0.0;
    vtkIdType c = -1;
    int subId = 0, inside = 0;
    if (locator->FindClosestPointWithinRadius(x, radius, closest, cell, c, subId, dist2, inside))
    {
      // on the mesh's boundary (to rounding) is inside
      const bool on = dist2 <= touching * touching;
      s.Kind[v] = on ? mgm::SkinKind::Inside : mgm::SkinKind::Projected;
      s.Source[v] = source[c];
      projected += on ? 0 : 1;
      bindOutside(v, c, closest, cell);
      continue;
    }
    ++orphans;
    firstOrphan = firstOrphan < 0 ? v : firstOrphan;
    if (this->Orphans == NEAREST_CELL)
    {
      locator->FindClosestPoint(x, closest, cell, c, subId, dist2);
      s.Source[v] = c >= 0 ? source[c] : -1;
      if (c >= 0)
      {
        bindOutside(v, c, closest, cell);
      }
    }
  }
  this->NumberOfInside = n - projected - orphans;
  this->NumberOfProjected = projected;
  this->NumberOfOrphans = orphans;
  ++this->NumberOfBindings;
  auto where = [&](vtkIdType v)
  {
    return "(" + mgm::Number(s.RestSkin[3 * v]) + ", " + mgm::Number(s.RestSkin[3 * v + 1]) + ", " +
           mgm::Number(s.RestSkin[3 * v + 2]) + ")";
  };
  if (orphans == n)
  {
    throw mgm::Error("the surface lies entirely outside the mesh (its point 0 at " + where(0) +
                     ", none within " + mgm::Number(radius) +
                     " of a cell): give the surface at rest, in the mesh's units and place.");
  }
  if (orphans > 0 && this->Orphans == ORPHANS_ERROR)
  {
    throw mgm::Error(std::to_string(orphans) + " surface point(s) lie farther than " +
                     mgm::Number(radius) + " from the mesh (the first: point " +
                     std::to_string(firstOrphan) + " at " + where(firstOrphan) +
                     "): raise SearchRadius, or set Orphans to NearestCell or Static.");
  }
  s.Material = vtkSmartPointer<vtkUnsignedCharArray>::New();
  s.Material->SetName("MGM_SkinMaterial");
  s.Material->SetNumberOfTuples(surface->GetNumberOfCells());
  s.Material->FillValue(0);
  s.KindArray = vtkSmartPointer<vtkUnsignedCharArray>::New();
  s.KindArray->SetName("MGM_SkinBinding");
  s.KindArray->SetNumberOfTuples(n);
  std::copy(reinterpret_cast<const unsigned char*>(s.Kind.data()),
    reinterpret_cast<const unsigned char*>(s.Kind.data()) + n,
    s.KindArray->GetPointer(0));
  static_assert(sizeof(mgm::SkinKind) == 1, "copied as bytes");
  this->Assemble(chosen, weights, offsets, width);
}

void vtkMGMSkin::Resolve(vtkUnstructuredGrid* rest, vtkUnstructuredGrid* mesh)
{
  State& s = *this->Bound;
  CellsOf(mesh, s.CellOffsets, s.CellPoints);
  // the cells of each source cell (the pieces a tear made of it), by source
  const std::vector<std::int64_t> source = SourceCells(mesh);
  std::vector<std::int64_t> order(source.size());
  for (std::size_t c = 0; c < order.size(); ++c)
  {
    order[c] = static_cast<std::int64_t>(c);
  }
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::int64_t a, std::int64_t b) { return source[a] < source[b]; });
  std::vector<std::int64_t> sorted(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    sorted[k] = source[order[k]];
  }
  const auto n = static_cast<std::int64_t>(s.Kind.size());
  const int width = std::max(1, rest->GetMaxCellSize());
  std::vector<std::int64_t> chosen(static_cast<std::size_t>(n), -1);
  std::vector<double> weights(static_cast<std::size_t>(n * width), 0.0), offsets(3 * n, 0.0);
  const mgm::SkinBinding& before = s.Resolved; // (against the cells before this change)
  const bool known = before.Size() >= static_cast<std::size_t>(n) && !s.PreviousRestPoints.empty();
#pragma omp parallel
  {
    vtkNew<vtkGenericCell> cell;
    std::vector<double> w(static_cast<std::size_t>(width));
#pragma omp for schedule(dynamic, 1024)
    for (std::int64_t v = 0; v < n; ++v)
    {
      if (s.Source[v] < 0)
      {
        continue;
      }
      double x[3] = { s.RestSkin[3 * v], s.RestSkin[3 * v + 1], s.RestSkin[3 * v + 2] };
      const auto range = std::equal_range(sorted.begin(), sorted.end(), s.Source[v]);
      if (known && range.second - range.first == 1 && before.Cell[v] >= 0)
      {
        // a cell the tears left whole: its points renumbered, the same rest places in the
        // same order: the vertex keeps its weights (what a tear costs grows with the
        // vertices near it)
        const std::int64_t c = order[range.first - sorted.begin()];
        const std::int64_t* now = &s.CellPoints[s.CellOffsets[c]];
        const std::int64_t count = s.CellOffsets[c + 1] - s.CellOffsets[c];
        const std::int64_t* then = &before.Points[before.Offsets[v]];
        bool same = count == before.Offsets[v + 1] - before.Offsets[v];
        for (std::int64_t i = 0; same && i < count; ++i)
        {
          same = std::equal(&s.RestPoints[3 * now[i]],
            &s.RestPoints[3 * now[i]] + 3,
            &s.PreviousRestPoints[3 * then[i]]);
        }
        if (same)
        {
          chosen[v] = c;
          std::copy_n(&before.Weights[before.Offsets[v]], count, &weights[v * width]);
          std::copy_n(&before.Offset[3 * v], 3, &offsets[3 * v]);
          continue;
        }
      }
      double best = std::numeric_limits<double>::infinity(), nearest[3] = { 0, 0, 0 };
      for (auto k = range.first; k != range.second; ++k)
      {
        const std::int64_t c = order[k - sorted.begin()];
        rest->GetCell(c, cell);
        double closest[3], pcoords[3], dist2 = 0.0;
        int subId = 0;
        const int inside = cell->EvaluatePosition(x, closest, subId, pcoords, dist2, w.data());
        const double d = inside == 1 ? 0.0 : dist2;
        if (inside >= 0 && d < best)
        {
          best = d;
          chosen[v] = c;
          if (inside == 1)
          {
            std::copy(x, x + 3, nearest);
          }
          else
          {
            std::copy(closest, closest + 3, nearest);
          }
        }
      }
      if (chosen[v] < 0)
      {
        continue;
      }
      rest->GetCell(chosen[v], cell);
      if (cell->GetCellType() == VTK_POLYHEDRON || cell->GetCellType() == VTK_TETRA)
      {
        // a polyhedron's mean value weights miss its faces: the barycentric weights in the
        // tetrahedron of its triangulation that holds the vertex best (extrapolated a
        // little outside), exact for an affine motion, no offset
        PolyhedronWeights(cell, x, s.RestPoints, &weights[v * width]);
        continue;
      }
      // the weights at the nearest point of the piece (the vertex itself inside it), and
      // the offset that the cell's deformation carries
      double closest[3], pcoords[3], dist2 = 0.0;
      int subId = 0;
      cell->EvaluatePosition(nearest, closest, subId, pcoords, dist2, &weights[v * width]);
      for (int k = 0; k < 3; ++k)
      {
        offsets[3 * v + k] = x[k] - nearest[k];
      }
    }
  }
  this->Assemble(chosen, weights, offsets, width);
}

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
} // namespace

void vtkMGMSkin::Cut(vtkPolyData* surface, vtkUnstructuredGrid* rest, vtkUnstructuredGrid* mesh)
{
  State& s = *this->Bound;
  s.CutSurface = nullptr;
  s.SkinRest = s.RestSkin;
  s.SkinNormals = s.RestNormals;
  s.Spanning = 0;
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
  std::size_t capPoints = 0;
  for (const auto& rim : cut.Rims)
  {
    capPoints += rim.size();
  }
  const vtkIdType room = n + static_cast<vtkIdType>(cut.Added.size() + capPoints + cut.Rims.size());
  // room for the points the cut adds (a cap's centre copies a point in place), the
  // surface's own points copied a whole array at a time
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
  auto place = [&](vtkIdType id, const mgm::SkinCutPoint& a)
  {
    outPD->InterpolateEdge(inPD, id, a.A, a.B, a.T);
    double x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = s.RestSkin[3 * a.A + k] + a.T * (s.RestSkin[3 * a.B + k] - s.RestSkin[3 * a.A + k]);
    }
    return std::array<double, 3>{ x[0], x[1], x[2] };
  };
  for (std::size_t k = 0; k < cut.Added.size(); ++k)
  {
    const mgm::SkinCutPoint& a = cut.Added[k];
    const auto x = place(n + static_cast<vtkIdType>(k), a);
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
  // the caps: each rim's points again (their own texture coordinates and normal), bound as
  // the points they copy, triangulated at rest
  std::vector<std::int64_t> polygonOffsets(cut.Offsets), polygonPoints(cut.Points);
  std::vector<std::int64_t> parent(cut.Parent);
  std::vector<unsigned char> material(cut.Parent.size(), 0);
  vtkDataArray* uvs = outPD->GetTCoords();
  vtkDataArray* normals = outPD->GetNormals();
  vtkIdType next = n + static_cast<vtkIdType>(cut.Added.size());
  for (std::size_t r = 0; r < cut.Rims.size(); ++r)
  {
    const std::vector<std::int64_t>& rim = cut.Rims[r];
    std::vector<double> uv;
    double normal[3];
    CapFrame(rim, s.SkinRest, uv, normal);
    vtkNew<vtkIdList> loop;
    vtkNew<vtkPoints> at;
    for (std::size_t i = 0; i < rim.size(); ++i, ++next)
    {
      const std::int64_t from = rim[i];
      if (from < n)
      {
        outPD->CopyData(inPD, from, next);
      }
      else
      {
        place(next, cut.Added[from - n]);
      }
      if (uvs && uvs->GetNumberOfComponents() >= 2)
      {
        uvs->SetComponent(next, 0, uv[2 * i]);
        uvs->SetComponent(next, 1, uv[2 * i + 1]);
      }
      if (normals && normals->GetNumberOfComponents() == 3)
      {
        normals->SetTuple(next, normal);
      }
      s.SkinRest.insert(s.SkinRest.end(), &s.SkinRest[3 * from], &s.SkinRest[3 * from] + 3);
      const std::int64_t b = s.Resolved.Offsets[from], e = s.Resolved.Offsets[from + 1];
      s.Resolved.Add(s.Resolved.Kind[from],
        s.Resolved.Cell[from],
        s.Resolved.Points.data() + b,
        s.Resolved.Weights.data() + b,
        static_cast<std::size_t>(e - b),
        &s.Resolved.Offset[3 * from]);
      loop->InsertNextId(next);
      at->InsertNextPoint(&s.SkinRest[3 * from]);
    }
    // triangulated in the rim's plane, every rim point kept (CGAL); a rim that crosses
    // itself in its plane (a fold of a few 1e-9 where the crack meets a skin corner) is a
    // fan around its centre, which moves as the mean of the rim's points
    std::vector<std::int64_t> corners = mgm::TriangulateRim(uv);
    if (corners.empty())
    {
      const vtkIdType centre = next++;
      std::vector<std::int64_t> members(static_cast<std::size_t>(loop->GetNumberOfIds()));
      for (vtkIdType i = 0; i < loop->GetNumberOfIds(); ++i)
      {
        members[i] = loop->GetId(i);
      }
      s.Resolved.AddMean(members);
      std::array<double, 3> mean{ 0.0, 0.0, 0.0 };
      for (vtkIdType i = 0; i < loop->GetNumberOfIds(); ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          mean[k] +=
            s.SkinRest[3 * loop->GetId(i) + k] / static_cast<double>(loop->GetNumberOfIds());
        }
      }
      s.SkinRest.insert(s.SkinRest.end(), mean.begin(), mean.end());
      outPD->CopyData(outPD, loop->GetId(0), centre);
      if (uvs && uvs->GetNumberOfComponents() >= 2)
      {
        uvs->SetComponent(centre, 0, 0.5);
        uvs->SetComponent(centre, 1, 0.5);
      }
      if (normals && normals->GetNumberOfComponents() == 3)
      {
        normals->SetTuple(centre, normal);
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
        polygonPoints.push_back(loop->GetId(corners[k + c]));
      }
      polygonOffsets.push_back(static_cast<std::int64_t>(polygonPoints.size()));
      parent.push_back(cut.RimPolygon[r]);
      material.push_back(1);
    }
  }
  // the polygons' cell data: their input polygon's (a cap, a polygon beside its rim)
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
  // the polygons, given as arrays (64-bit ids as they are)
  static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "ids handed over as they are");
  vtkNew<vtkIdTypeArray> cellOffsets, connectivity;
  cellOffsets->SetNumberOfTuples(static_cast<vtkIdType>(polygonOffsets.size()));
  std::copy(polygonOffsets.begin(), polygonOffsets.end(), cellOffsets->GetPointer(0));
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(polygonPoints.size()));
  std::copy(polygonPoints.begin(), polygonPoints.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(cellOffsets, connectivity);
  out->SetPolys(polys);
  // every point's kind, its rest normal
  const vtkIdType total = next;
  s.KindArray = vtkSmartPointer<vtkUnsignedCharArray>::New();
  s.KindArray->SetName("MGM_SkinBinding");
  s.KindArray->SetNumberOfTuples(total);
  for (vtkIdType v = 0; v < total; ++v)
  {
    s.KindArray->SetValue(v, static_cast<unsigned char>(s.Resolved.Kind[v]));
  }
  if (normals && normals->GetNumberOfComponents() == 3)
  {
    s.SkinNormals.resize(3 * static_cast<std::size_t>(total));
    for (vtkIdType v = 0; v < total; ++v)
    {
      normals->GetTuple(v, &s.SkinNormals[3 * v]);
    }
  }
  s.GradientOfVertex.resize(static_cast<std::size_t>(total), -1);
  std::unordered_map<std::int64_t, std::int64_t> gradientOfCell;
  for (std::size_t k = 0; k < s.Cells.size(); ++k)
  {
    gradientOfCell.emplace(s.Cells[k], static_cast<std::int64_t>(k));
  }
  for (vtkIdType v = n; v < total; ++v)
  {
    const std::int64_t c = s.Resolved.Cell[v];
    const auto found = gradientOfCell.emplace(c, static_cast<std::int64_t>(s.Cells.size()));
    if (found.second)
    {
      s.Cells.push_back(c);
    }
    s.GradientOfVertex[v] = found.first->second;
  }
  s.CutSurface = out;
}

void vtkMGMSkin::Evaluate(vtkUnstructuredGrid* mesh, vtkPolyData* surface, vtkPolyData* output)
{
  State& s = *this->Bound;
  const double* moved = nullptr;
  auto* coordinates = vtkDoubleArray::SafeDownCast(mesh->GetPoints()->GetData());
  if (coordinates)
  {
    moved = coordinates->GetPointer(0); // (double points: read in place)
  }
  else
  {
    mgm::vtk::CopyPoints(mesh->GetPoints(), s.Moved);
    moved = s.Moved.data();
  }
  mgm::CellDeformations(
    s.CellOffsets.data(), s.CellPoints.data(), s.Cells, s.RestPoints.data(), moved, s.Gradients);
  const vtkIdType n = static_cast<vtkIdType>(s.Resolved.Size());
  vtkPolyData* skinAtRest = s.CutSurface ? s.CutSurface.Get() : surface;
  vtkNew<vtkDoubleArray> skin;
  skin->SetNumberOfComponents(3);
  skin->SetNumberOfTuples(n);
  vtkSmartPointer<vtkDoubleArray> normals;
  vtkDataArray* restNormals = skinAtRest->GetPointData()->GetNormals();
  if (!s.SkinNormals.empty() && restNormals)
  {
    normals = vtkSmartPointer<vtkDoubleArray>::New();
    normals->SetName(restNormals->GetName() ? restNormals->GetName() : "Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
  }
  mgm::EvaluateSkin(s.Resolved,
    moved,
    s.SkinRest.data(),
    s.Gradients,
    s.GradientOfVertex,
    skin->GetPointer(0),
    normals ? s.SkinNormals.data() : nullptr,
    normals ? normals->GetPointer(0) : nullptr);
  output->ShallowCopy(skinAtRest);
  vtkNew<vtkPoints> points;
  points->SetData(skin);
  output->SetPoints(points);
  if (normals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  output->GetPointData()->AddArray(s.KindArray);
  if (!s.CutSurface)
  {
    output->GetCellData()->AddArray(s.Material); // (the asset's own polygons: 0)
  }
  if (mesh->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      mesh->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  }
}

vtkIdType vtkMGMSkin::GetNumberOfSpanningPolygons() const
{
  return static_cast<vtkIdType>(this->Bound->Spanning);
}

void vtkMGMSkin::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* modes[] = { "Error", "NearestCell", "Static" };
  os << indent << "SearchRadius: " << this->SearchRadius << "\n";
  os << indent << "Orphans: " << modes[this->Orphans] << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "NumberOfInside: " << this->NumberOfInside << "\n";
  os << indent << "NumberOfProjected: " << this->NumberOfProjected << "\n";
  os << indent << "NumberOfOrphans: " << this->NumberOfOrphans << "\n";
  os << indent << "NumberOfBindings: " << this->NumberOfBindings << "\n";
}
