// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMSkin.h"

#include "MGMError.h"
#include "MGMSkin.h"
#include "MGMValidation.h"
#include "vtkMGMExecutive.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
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
  // the mesh's cells when the binding was last resolved
  std::array<long long, 3> Topology{ -1, -1, -1 };
  std::vector<double> RestPoints;
  std::vector<std::int64_t> CellOffsets, CellPoints;
  mgm::SkinBinding Resolved;
  std::vector<std::int64_t> Cells, GradientOfVertex;
  std::vector<double> Gradients, Moved;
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
 * or the nearest to holding it); `rest` holds the mesh's points at rest.
 */
void PolyhedronWeights(vtkGenericCell* cell,
  const double x[3],
  const std::vector<double>& rest,
  double* weights)
{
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
      rest = RestMesh(mesh, s.RestPoints);
    }
    const bool surfaceChanged = s.Surface != surface || s.SurfaceTime != surface->GetMTime();
    if (surfaceChanged ||
        (rest && !std::equal(s.RestBounds.begin(), s.RestBounds.end(), rest->GetBounds())))
    {
      rest = rest ? rest : RestMesh(mesh, s.RestPoints);
      this->Bind(surface, rest, mesh);
      s.Topology = { -1, -1, -1 };
    }
    if (topology != s.Topology)
    {
      this->Resolve(rest, mesh);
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
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(rest);
  locator->BuildLocator();
  const std::vector<std::int64_t> source = SourceCells(mesh);
  const auto n = static_cast<std::int64_t>(s.RestSkin.size() / 3);
  s.Kind.assign(static_cast<std::size_t>(n), mgm::SkinKind::Orphan);
  s.Source.assign(static_cast<std::size_t>(n), -1);
  const int cellSize = std::max(1, rest->GetMaxCellSize());
  // inside a volumetric cell (thread-safe searches, a cell and weights per thread)
#pragma omp parallel
  {
    vtkNew<vtkGenericCell> cell;
    std::vector<double> weights(static_cast<std::size_t>(cellSize));
#pragma omp for schedule(dynamic, 1024)
    for (std::int64_t v = 0; v < n; ++v)
    {
      double x[3] = { s.RestSkin[3 * v], s.RestSkin[3 * v + 1], s.RestSkin[3 * v + 2] };
      double pcoords[3];
      int subId = 0;
      const vtkIdType c = locator->FindCell(x, 0.0, cell, subId, pcoords, weights.data());
      if (c >= 0 && vtkCellTypes::GetDimension(rest->GetCellType(c)) == 3)
      {
        s.Kind[v] = mgm::SkinKind::Inside;
        s.Source[v] = source[c];
      }
    }
  }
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
      continue;
    }
    ++orphans;
    firstOrphan = firstOrphan < 0 ? v : firstOrphan;
    if (this->Orphans == NEAREST_CELL)
    {
      locator->FindClosestPoint(x, closest, cell, c, subId, dist2);
      s.Source[v] = c >= 0 ? source[c] : -1;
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
  s.KindArray = vtkSmartPointer<vtkUnsignedCharArray>::New();
  s.KindArray->SetName("MGM_SkinBinding");
  s.KindArray->SetNumberOfTuples(n);
  std::copy(reinterpret_cast<const unsigned char*>(s.Kind.data()),
    reinterpret_cast<const unsigned char*>(s.Kind.data()) + n,
    s.KindArray->GetPointer(0));
  static_assert(sizeof(mgm::SkinKind) == 1, "copied as bytes");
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
      if (cell->GetCellType() == VTK_POLYHEDRON)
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
  const vtkIdType n = static_cast<vtkIdType>(s.Kind.size());
  vtkNew<vtkDoubleArray> skin;
  skin->SetNumberOfComponents(3);
  skin->SetNumberOfTuples(n);
  vtkSmartPointer<vtkDoubleArray> normals;
  vtkDataArray* restNormals = surface->GetPointData()->GetNormals();
  if (!s.RestNormals.empty() && restNormals)
  {
    normals = vtkSmartPointer<vtkDoubleArray>::New();
    normals->SetName(restNormals->GetName() ? restNormals->GetName() : "Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
  }
  mgm::EvaluateSkin(s.Resolved,
    moved,
    s.RestSkin.data(),
    s.Gradients,
    s.GradientOfVertex,
    skin->GetPointer(0),
    normals ? s.RestNormals.data() : nullptr,
    normals ? normals->GetPointer(0) : nullptr);
  output->ShallowCopy(surface);
  vtkNew<vtkPoints> points;
  points->SetData(skin);
  output->SetPoints(points);
  if (normals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  output->GetPointData()->AddArray(s.KindArray);
  if (mesh->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      mesh->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  }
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
