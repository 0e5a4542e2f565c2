// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMSkin.h"
#include "vtkMGMSkinState.h"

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
#include <vector>

vtkStandardNewMacro(vtkMGMSkin);

using namespace mgm::vtk::skin;

vtkMGMSkin::vtkMGMSkin()
  : Bound(new State)
{
  this->SetNumberOfInputPorts(3);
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
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // (the crack faces, for ShowInnerCracks)
  }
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
  vtkDataSet* cracks = this->GetNumberOfInputConnections(2) > 0 && this->ShowInnerCracks
                         ? vtkDataSet::GetData(inputVector[2], 0)
                         : nullptr;
  try
  {
    const mgm::vtk::ThreadScope threads(this->NumberOfThreads);
    // a mesh split over processes: the skin is the first process's, on the pieces gathered
    // there (the others' outputs are empty), so it equals one process's
    vtkSmartPointer<vtkUnstructuredGrid> whole, wholeCracks;
    if (vtkMultiProcessController* controller =
          mgm::vtk::PiecesController(outputVector->GetInformationObject(0)))
    {
      try
      {
        whole = mgm::vtk::GatherOnFirst(controller, mesh);
        if (cracks)
        {
          wholeCracks = mgm::vtk::GatherOnFirst(controller, cracks);
        }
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
      cracks = cracks ? wholeCracks.Get() : nullptr;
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
      s.RestFrames.clear();
    }
    const bool surfaceChanged = s.Surface != surface || s.SurfaceTime != surface->GetMTime();
    if (surfaceChanged ||
        (rest && !std::equal(s.RestBounds.begin(), s.RestBounds.end(), rest->GetBounds())))
    {
      rest = rest ? rest : RestMesh(mesh, s.RestPoints);
      this->Bind(surface, rest, mesh); // (bound to the cells as they are)
      this->UpdateProgress(0.5);
      this->Cut(surface, rest, mesh);
      s.Topology = topology;
      this->UpdateProgress(0.9);
    }
    else if (topology != s.Topology)
    {
      this->Resolve(rest, mesh);
      this->UpdateProgress(0.5);
      this->Cut(surface, rest, mesh);
      s.Topology = topology;
      this->UpdateProgress(0.9);
    }
    this->Evaluate(mesh, surface, output);
    if (this->ShowInnerCracks)
    {
      if (!cracks)
      {
        throw mgm::Error("ShowInnerCracks needs the crack faces on port 2: connect MGM Tear's "
                         "output 1 with SetCracksConnection (MGM Mapping connects its own).");
      }
      this->AppendInnerCracks(cracks, output);
    }
    this->UpdateProgress(1.0);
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
  }
  s.Cells.clear();
  s.RestFrames.clear();
  mgm::IndexCellsOfVertices(s.Resolved.Cell, 0, s.Cells, s.GradientOfVertex);
}

void vtkMGMSkin::FindInside(vtkUnstructuredGrid* rest,
  const std::vector<std::int64_t>& source,
  Search& found,
  vtkStaticCellLocator* locator)
{
  State& s = *this->Bound;
  const auto n = static_cast<std::int64_t>(s.RestSkin.size() / 3);
  std::vector<std::int64_t>& chosen = found.Chosen;
  std::vector<double>& weights = found.Weights;
  const int width = found.Width;
  if (TetrahedraOnly(rest))
  {
    // tetrahedra: each vertex in the star of its nearest mesh point (a point locator, in
    // parallel), the cell locator only for those that are in none
    vtkNew<vtkStaticPointLocator> nearest;
    nearest->SetDataSet(rest);
    nearest->BuildLocator();
    std::vector<std::int64_t> near(static_cast<std::size_t>(n)),
      located(static_cast<std::size_t>(n));
    std::vector<double> barycentric(4 * static_cast<std::size_t>(n));
    const std::int64_t block = std::max<std::int64_t>(1, (n + 9) / 10); // (10 progress steps)
    for (std::int64_t first = 0; first < n; first += block)
    {
      const std::int64_t last = std::min(n, first + block);
#pragma omp parallel for schedule(static)
      for (std::int64_t v = first; v < last; ++v)
      {
        near[v] = nearest->FindClosestPoint(&s.RestSkin[3 * v]);
      }
      this->UpdateProgress(0.25 * static_cast<double>(last) / static_cast<double>(n));
    }
    mgm::LocateInTetrahedra(s.CellOffsets.data(),
      s.CellPoints.data(),
      s.CellOffsets.size() - 1,
      s.RestPoints.data(),
      s.RestPoints.size() / 3,
      s.RestSkin.data(),
      near.data(),
      static_cast<std::size_t>(n),
      located.data(),
      barycentric.data(),
      [this](double done) { this->UpdateProgress(0.25 + 0.2 * done); });
    for (std::int64_t v = 0; v < n; ++v)
    {
      if (located[v] >= 0)
      {
        s.Kind[v] = mgm::SkinKind::Inside;
        s.Source[v] = source[located[v]];
        chosen[v] = located[v];
        std::copy_n(&barycentric[4 * v], 4, &weights[v * width]);
      }
    }
  }
  const bool searchAll = std::find(chosen.begin(), chosen.end(), std::int64_t(-1)) != chosen.end();
  if (searchAll) // (the cell locator built only for vertices not found yet)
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
}

void vtkMGMSkin::FindOutside(vtkUnstructuredGrid* rest,
  const std::vector<std::int64_t>& source,
  Search& found,
  vtkStaticCellLocator* locator,
  double radius,
  double touching,
  vtkIdType& projected,
  vtkIdType& orphans,
  vtkIdType& firstOrphan)
{
  State& s = *this->Bound;
  const auto n = static_cast<std::int64_t>(s.RestSkin.size() / 3);
  std::vector<std::int64_t>& chosen = found.Chosen;
  std::vector<double>& weights = found.Weights;
  std::vector<double>& offsets = found.Offsets;
  const int width = found.Width;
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
    mgm::vtk::CopyTuples3(normals, surface->GetNumberOfPoints(), s.RestNormals);
  }
  const double* b = s.RestBounds.data();
  const double diagonal = std::hypot(b[1] - b[0], b[3] - b[2], b[5] - b[4]);
  const double radius = this->SearchRadius >= 0.0 ? this->SearchRadius : 0.02 * diagonal;
  const double touching = 1e-9 * diagonal;
  const std::vector<std::int64_t> source = SourceCells(mesh);
  const auto n = static_cast<std::int64_t>(s.RestSkin.size() / 3);
  s.Kind.assign(static_cast<std::size_t>(n), mgm::SkinKind::Orphan);
  s.Source.assign(static_cast<std::size_t>(n), -1);
  // the binding against the cells as they are (the search gives each vertex's cell and
  // weights: no second pass)
  Search found;
  found.Width = std::max(1, rest->GetMaxCellSize());
  found.Chosen.assign(static_cast<std::size_t>(n), -1);
  found.Weights.assign(static_cast<std::size_t>(n * found.Width), 0.0);
  found.Offsets.assign(3 * static_cast<std::size_t>(n), 0.0);
  CellsOf(mesh, s.CellOffsets, s.CellPoints);
  vtkNew<vtkStaticCellLocator> locator;
  this->FindInside(rest, source, found, locator);
  vtkIdType orphans = 0, firstOrphan = -1, projected = 0;
  this->FindOutside(
    rest, source, found, locator, radius, touching, projected, orphans, firstOrphan);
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
  s.KindArray = KindArray(s.Kind, n);
  s.PointIds = PointIdArray(Identity(static_cast<std::size_t>(n)));
  this->Assemble(found.Chosen, found.Weights, found.Offsets, found.Width);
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
/// True when `kept` holds `n` tuples and only the filter holds it (and, for points, their
/// array): the next frame can be written into it.
bool Reusable(const vtkSmartPointer<vtkDoubleArray>& kept, vtkIdType n)
{
  return kept && kept->GetReferenceCount() == 1 && kept->GetNumberOfTuples() == n;
}
bool Reusable(const vtkSmartPointer<vtkPoints>& kept, vtkIdType n)
{
  vtkDataArray* data = kept ? kept->GetData() : nullptr;
  return data && kept->GetReferenceCount() == 1 && data->GetReferenceCount() == 1 &&
         vtkDoubleArray::SafeDownCast(data) && data->GetNumberOfTuples() == n;
}
} // namespace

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
  if (s.RestFrames.size() != mgm::RestFrameSize * s.Cells.size())
  {
    s.RestFrames =
      mgm::CellRestFrames(s.CellOffsets.data(), s.CellPoints.data(), s.Cells, s.RestPoints.data());
  }
  mgm::CellDeformations(s.CellOffsets.data(),
    s.CellPoints.data(),
    s.Cells,
    s.RestPoints.data(),
    s.RestFrames,
    moved,
    s.Gradients);
  const vtkIdType n = static_cast<vtkIdType>(s.Resolved.Size());
  vtkPolyData* skinAtRest = s.CutSurface ? s.CutSurface.Get() : surface;
  output->Initialize(); // (the last frame's arrays let go of, to be written again)
  if (!Reusable(s.FramePoints, n))
  {
    s.FramePoints = vtkSmartPointer<vtkPoints>::New();
    s.FramePoints->SetDataTypeToDouble();
    s.FramePoints->SetNumberOfPoints(n);
  }
  auto* skin = vtkDoubleArray::SafeDownCast(s.FramePoints->GetData());
  vtkDataArray* normals = nullptr;
  vtkDataArray* restNormals = skinAtRest->GetPointData()->GetNormals();
  if (!s.SkinNormals.empty() && restNormals)
  {
    if (!Reusable(s.FrameNormals, n))
    {
      s.FrameNormals = vtkSmartPointer<vtkDoubleArray>::New();
      s.FrameNormals->SetNumberOfComponents(3);
      s.FrameNormals->SetNumberOfTuples(n);
    }
    s.FrameNormals->SetName(restNormals->GetName() ? restNormals->GetName() : "Normals");
    normals = s.FrameNormals;
  }
  mgm::EvaluateSkin(s.Resolved,
    moved,
    s.SkinRest.data(),
    s.Gradients,
    s.GradientOfVertex,
    skin->GetPointer(0),
    normals ? s.SkinNormals.data() : nullptr,
    normals ? s.FrameNormals->GetPointer(0) : nullptr);
  skin->Modified();
  s.FramePoints->Modified();
  output->ShallowCopy(skinAtRest);
  output->SetPoints(s.FramePoints);
  if (normals)
  {
    normals->Modified();
    output->GetPointData()->SetNormals(normals);
  }
  output->GetPointData()->AddArray(s.KindArray);
  output->GetPointData()->AddArray(s.PointIds);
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
  os << indent << "ShowInnerCracks: " << (this->ShowInnerCracks ? "on" : "off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "NumberOfInside: " << this->NumberOfInside << "\n";
  os << indent << "NumberOfProjected: " << this->NumberOfProjected << "\n";
  os << indent << "NumberOfOrphans: " << this->NumberOfOrphans << "\n";
  os << indent << "NumberOfBindings: " << this->NumberOfBindings << "\n";
}
