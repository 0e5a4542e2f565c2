// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMTearOutput.h"

#include "MGMFilter.h"
#include "MGMGeometry.h"
#include "MGMInterpolation.h"
#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

namespace mgm
{
namespace vtk
{
namespace
{
constexpr int EventWidth = 11; // the components of MGM_TearEvents
} // namespace

void TearOutput::BuildCells(const TearTimeline& timeline,
  const MeshTopology& topology,
  vtkUnstructuredGrid* input,
  mgm::TearExchange* exchange)
{
  const mgm::TearingMesh& mesh = timeline.Torn();
  const mgm::VolumeCells& cells = mesh.Cells;
  const std::size_t original = topology.Cells.NumberOfCells();
  this->Built.Types = vtkSmartPointer<vtkUnsignedCharArray>::New();
  this->Built.CellArray = vtkSmartPointer<vtkCellArray>::New();
  this->Built.FaceLocations = vtkSmartPointer<vtkIdTypeArray>::New();
  this->Built.Faces = vtkSmartPointer<vtkIdTypeArray>::New();
  bool polyhedra = false;
  std::vector<vtkIdType> points;
  std::vector<std::pair<std::int64_t, std::int64_t>> renamed;
  // a piece's output: only the points its cells use (a piece also holds points that
  // only other pieces' cells, or its ghost cells, use)
  this->Built.KeptPoints.clear();
  this->Built.OutputPoint.clear();
  if (timeline.Piece())
  {
    std::vector<char> used(mesh.NumberOfPoints(), 0);
    for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
    {
      for (std::int64_t i = cells.FaceOffsets[cells.CellFaceOffsets[c]];
           mesh.Alive[c] && i < cells.FaceOffsets[cells.CellFaceOffsets[c + 1]];
           ++i)
      {
        used[cells.FacePoints[i]] = 1;
      }
    }
    this->Built.OutputPoint.assign(mesh.NumberOfPoints(), -1);
    for (std::size_t v = 0; v < used.size(); ++v)
    {
      if (used[v])
      {
        this->Built.OutputPoint[v] = static_cast<vtkIdType>(this->Built.KeptPoints.size());
        this->Built.KeptPoints.push_back(static_cast<std::int64_t>(v));
      }
    }
  }
  auto out = [&](std::vector<vtkIdType>& ids)
  {
    for (vtkIdType& v : ids)
    {
      v = this->Built.OutputPoint.empty() ? v : this->Built.OutputPoint[v];
    }
  };
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (!mesh.Alive[c])
    {
      continue;
    }
    const std::int64_t firstFace = cells.CellFaceOffsets[c], endFace = cells.CellFaceOffsets[c + 1];
    const int type = c < original ? input->GetCellType(topology.CellIds[c]) : VTK_POLYHEDRON;
    points.clear();
    if (c < original && type != VTK_POLYHEDRON)
    {
      // an input cell: its own point order, with the ids the tears gave it
      vtkIdType n;
      const vtkIdType* ids;
      input->GetCellPoints(topology.CellIds[c], n, ids);
      renamed.clear();
      for (std::int64_t i = cells.FaceOffsets[firstFace]; i < cells.FaceOffsets[endFace]; ++i)
      {
        if (cells.FacePoints[i] != topology.Cells.FacePoints[i])
        {
          renamed.emplace_back(topology.Cells.FacePoints[i], cells.FacePoints[i]);
        }
      }
      for (vtkIdType k = 0; k < n; ++k)
      {
        const auto found = std::find_if(renamed.begin(),
          renamed.end(),
          [&](const std::pair<std::int64_t, std::int64_t>& r) { return r.first == ids[k]; });
        points.push_back(found == renamed.end() ? ids[k] : found->second);
      }
      this->Built.Types->InsertNextValue(static_cast<unsigned char>(type));
      out(points);
      this->Built.CellArray->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
      this->Built.FaceLocations->InsertNextValue(-1);
      continue;
    }
    const std::vector<std::int64_t> distinct = cells.CellPoints(c);
    const bool outward = mgm::CellVolume(cells, c, mesh.Rest.data()) > 0.0;
    if (distinct.size() == 4 && endFace - firstFace == 4)
    {
      // a tetrahedron, ordered so that VTK sees it positive
      points.assign(distinct.begin(), distinct.end());
      if (mgm::TetrahedronVolume(&mesh.Rest[3 * points[0]],
            &mesh.Rest[3 * points[1]],
            &mesh.Rest[3 * points[2]],
            &mesh.Rest[3 * points[3]]) < 0.0)
      {
        std::swap(points[1], points[2]);
      }
      this->Built.Types->InsertNextValue(VTK_TETRA);
      out(points);
      this->Built.CellArray->InsertNextCell(4, points.data());
      this->Built.FaceLocations->InsertNextValue(-1);
      continue;
    }
    // a polyhedron, faces turned outwards
    polyhedra = true;
    points.assign(distinct.begin(), distinct.end());
    this->Built.Types->InsertNextValue(VTK_POLYHEDRON);
    out(points);
    this->Built.CellArray->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
    this->Built.FaceLocations->InsertNextValue(this->Built.Faces->GetNumberOfValues());
    this->Built.Faces->InsertNextValue(endFace - firstFace);
    for (std::int64_t f = firstFace; f < endFace; ++f)
    {
      const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
      this->Built.Faces->InsertNextValue(e - b);
      for (std::int64_t i = 0; i < e - b; ++i)
      {
        const std::int64_t v = cells.FacePoints[outward || i == 0 ? b + i : e - i];
        this->Built.Faces->InsertNextValue(
          this->Built.OutputPoint.empty() ? v : this->Built.OutputPoint[v]);
      }
    }
  }
  if (!polyhedra)
  {
    this->Built.FaceLocations = nullptr;
    this->Built.Faces = nullptr;
  }
  // fragments and the surface of every fragment, crack faces included
  if (timeline.Piece())
  {
    mgm::PieceFaceConnectivity(mesh,
      *timeline.Piece(),
      *exchange,
      this->Built.Fragments,
      this->Built.NumberOfFragments,
      this->Built.BoundaryFaces);
  }
  else
  {
    mgm::FaceConnectivity(
      mesh, this->Built.Fragments, this->Built.NumberOfFragments, this->Built.BoundaryFaces);
  }
  this->Built.Surface = vtkSmartPointer<vtkCellArray>::New();
  for (std::int64_t f : this->Built.BoundaryFaces)
  {
    const std::int64_t b = cells.FaceOffsets[f], e = cells.FaceOffsets[f + 1];
    points.assign(cells.FacePoints.begin() + b, cells.FacePoints.begin() + e);
    out(points);
    this->Built.Surface->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
  }
}

void TearOutput::Remember()
{
  if (this->Built.State.first < 0)
  {
    return;
  }
  const auto state = this->Built.State;
  this->Recent.erase(std::remove_if(this->Recent.begin(),
                       this->Recent.end(),
                       [state](const Topology& t) { return t.State == state; }),
    this->Recent.end());
  this->Recent.push_back(this->Built);
  if (this->Recent.size() > 4) // (the oldest goes)
  {
    this->Recent.erase(this->Recent.begin());
  }
}

bool TearOutput::Recall(const std::pair<int, std::size_t>& state)
{
  const auto found = std::find_if(this->Recent.begin(),
    this->Recent.end(),
    [&state](const Topology& t) { return t.State == state; });
  if (found == this->Recent.end())
  {
    return false;
  }
  this->Built = *found;
  this->Recent.erase(found);
  return true;
}

void TearOutput::Write(const TearTimeline& timeline,
  const MeshTopology& topology,
  vtkUnstructuredGrid* input,
  vtkIdTypeArray* association,
  vtkDoubleArray* associationWeights,
  vtkUnstructuredGrid* output,
  vtkPolyData* surface,
  vtkMultiProcessController* controller,
  mgm::TearExchange* exchange)
{
  const mgm::TearingMesh& mesh = timeline.Torn();
  const std::vector<double>& positions = timeline.Positions();
  // the cells of this state of the mesh: built, or as built when the walk was there before
  // (the same decision on every piece: the states are the same)
  const std::pair<int, std::size_t> state = timeline.MeshState();
  if (this->Built.State != state)
  {
    this->Remember();
    if (!this->Recall(state))
    {
      this->Built = Topology();
      this->BuildCells(timeline, topology, input, exchange);
      this->Built.State = state;
    }
  }
  const auto n = static_cast<vtkIdType>(this->NumberOfOutputPoints(mesh));
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    std::copy_n(&positions[3 * this->MeshPoint(v)], 3, xyz->GetPointer(3 * v));
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  output->SetPoints(points);
  if (this->Built.FaceLocations)
  {
    output->SetCells(
      this->Built.Types, this->Built.CellArray, this->Built.FaceLocations, this->Built.Faces);
  }
  else
  {
    output->SetCells(this->Built.Types, this->Built.CellArray);
  }
  const decltype(QuietStep::Key) key{
    timeline.Records().size(), input, input->GetNumberOfPoints()
  };
  if (this->Built.Kept.PointData && this->Built.Kept.Key == key)
  {
    // no tear since the step before: its cells and data, shared; the points and their
    // displacements new
    output->GetPointData()->ShallowCopy(this->Built.Kept.PointData);
    output->GetPointData()->AddArray(this->Displacement(timeline));
    output->GetCellData()->ShallowCopy(this->Built.Kept.CellData);
    this->WriteEvents(timeline, topology, input, output);
    surface->SetPoints(output->GetPoints());
    surface->SetPolys(this->Built.Surface);
    surface->GetPointData()->ShallowCopy(output->GetPointData());
    surface->GetCellData()->ShallowCopy(this->Built.Kept.SurfaceCellData);
    return;
  }
  this->WritePointData(timeline, input, association, associationWeights, output, controller);
  this->WriteCellData(timeline, topology, input, output);
  this->WriteEvents(timeline, topology, input, output);
  this->WriteSurface(timeline, output, surface);
  this->Built.Kept.Key = key;
  this->Built.Kept.PointData = vtkSmartPointer<vtkPointData>::New();
  this->Built.Kept.PointData->ShallowCopy(output->GetPointData());
  this->Built.Kept.CellData = vtkSmartPointer<vtkCellData>::New();
  this->Built.Kept.CellData->ShallowCopy(output->GetCellData());
  this->Built.Kept.SurfaceCellData = vtkSmartPointer<vtkCellData>::New();
  this->Built.Kept.SurfaceCellData->ShallowCopy(surface->GetCellData());
}

vtkSmartPointer<vtkDoubleArray> TearOutput::Displacement(const TearTimeline& timeline) const
{
  const mgm::TearingMesh& mesh = timeline.Torn();
  const std::vector<double>& positions = timeline.Positions();
  const auto n = static_cast<vtkIdType>(this->NumberOfOutputPoints(mesh));
  auto displacement = vtkSmartPointer<vtkDoubleArray>::New();
  displacement->SetName(mgm::vtk::DisplacementName);
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  if (this->Built.KeptPoints.empty())
  {
    mgm::Difference(positions.data(),
      mesh.Rest.data(),
      3 * static_cast<std::size_t>(n),
      displacement->GetPointer(0));
  }
  for (vtkIdType v = 0; !this->Built.KeptPoints.empty() && v < n; ++v)
  {
    const std::size_t m = this->MeshPoint(v);
    mgm::Difference(&positions[3 * m], &mesh.Rest[3 * m], 3, displacement->GetPointer(3 * v));
  }
  return displacement;
}

void TearOutput::WritePointData(const TearTimeline& timeline,
  vtkUnstructuredGrid* input,
  vtkIdTypeArray* association,
  vtkDoubleArray* associationWeights,
  vtkUnstructuredGrid* output,
  vtkMultiProcessController* controller)
{
  const mgm::TearingMesh& mesh = timeline.Torn();
  const mgm::TearPieceNumbering* piece = timeline.Piece();
  const auto n = static_cast<vtkIdType>(this->NumberOfOutputPoints(mesh));
  // point data: the input's, from the point each point copies (an edge's point: its end)
  vtkNew<vtkIdList> from, to;
  from->SetNumberOfIds(n);
  to->SetNumberOfIds(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const std::int64_t data = mesh.DataPoint[this->MeshPoint(v)];
    from->SetId(v, piece ? piece->LocalPoint(data) : data);
    to->SetId(v, v);
  }
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(input->GetPointData(), n);
  outPD->CopyData(input->GetPointData(), from, to);
  if (piece)
  {
    // every point's global id: the input's, a new one for a point a tear added
    vtkNew<vtkIdTypeArray> globalIds;
    globalIds->SetName(input->GetPointData()->GetGlobalIds()
                         ? input->GetPointData()->GetGlobalIds()->GetName()
                         : "GlobalIds");
    globalIds->SetNumberOfTuples(n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      globalIds->SetValue(v, piece->WholePoint[this->MeshPoint(v)]);
    }
    outPD->SetGlobalIds(globalIds);
  }
  const int w = mesh.Width;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(
    association ? association->GetName() : mgm::vtk::ParticleIdsName); // (an empty piece: none)
  ids->SetNumberOfComponents(w);
  ids->SetNumberOfTuples(n);
  vtkIdType* idValues = ids->GetPointer(0);
  for (vtkIdType i = 0; i < n * w; ++i)
  {
    const std::int64_t p = mesh.Ids[this->MeshPoint(i / w) * w + i % w];
    idValues[i] = p < 0 ? -1 : timeline.IdOf(p);
  }
  outPD->AddArray(ids);
  if (associationWeights)
  {
    vtkNew<vtkDoubleArray> weights;
    weights->SetName(associationWeights->GetName());
    weights->SetNumberOfComponents(w);
    weights->SetNumberOfTuples(n);
    double* weightValues = weights->GetPointer(0);
    for (vtkIdType i = 0; i < n * w; ++i)
    {
      const std::size_t at = this->MeshPoint(i / w) * w + i % w;
      weightValues[i] = mesh.Ids[at] < 0 ? -1.0 : mesh.Weights[at];
    }
    outPD->AddArray(weights);
  }
  // the clusters of all pieces (the same particle set, the same id everywhere), labelled
  // again only when a tear changed the particles (a piece's labels are traded)
  if (!this->Built.ClustersKnown) // (once per state of the mesh: the same on every piece)
  {
    this->Built.Clusters = nullptr;
    const bool clustered = outPD->GetArray(mgm::vtk::ClusterName) != nullptr;
    if (piece ? mgm::vtk::SumOverPieces(controller, clustered ? 1 : 0) > 0 : clustered)
    {
      this->Built.Clusters = vtkSmartPointer<vtkIdTypeArray>::New();
      this->Built.Clusters->SetName(mgm::vtk::ClusterName);
      this->Built.Clusters->SetNumberOfTuples(n);
      static_assert(
        sizeof(vtkIdType) == sizeof(std::int64_t), "vtkIdType buffers read as std::int64_t");
      const auto* values = reinterpret_cast<const std::int64_t*>(ids->GetPointer(0));
      auto* labels = reinterpret_cast<std::int64_t*>(this->Built.Clusters->GetPointer(0));
      if (piece)
      {
        mgm::vtk::LabelClustersOfAllPieces(
          controller, values, static_cast<std::size_t>(n), w, labels);
      }
      else
      {
        mgm::LabelClusters(values, static_cast<std::size_t>(n), w, labels);
      }
    }
    this->Built.ClustersKnown = true;
  }
  if (this->Built.Clusters)
  {
    outPD->AddArray(this->Built.Clusters);
  }
  vtkNew<vtkIdTypeArray> sourcePoint;
  sourcePoint->SetName(mgm::vtk::SourcePointIdName);
  sourcePoint->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    sourcePoint->SetValue(v, mesh.SourcePoint[this->MeshPoint(v)]);
  }
  outPD->AddArray(this->Displacement(timeline));
  outPD->AddArray(sourcePoint);
}

void TearOutput::WriteCellData(const TearTimeline& timeline,
  const MeshTopology& topology,
  vtkUnstructuredGrid* input,
  vtkUnstructuredGrid* output) const
{
  const mgm::TearingMesh& mesh = timeline.Torn();
  // cell data: the input's, from the cell each cell comes from
  const vtkIdType numberOfCells = this->Built.Types->GetNumberOfValues();
  vtkNew<vtkIdList> fromCells, toCells;
  vtkNew<vtkIdTypeArray> sourceCell, fragment;
  sourceCell->SetName(mgm::vtk::SourceCellIdName);
  fragment->SetName(mgm::vtk::FragmentName);
  for (std::size_t c = 0; c < mesh.Cells.NumberOfCells(); ++c)
  {
    if (mesh.Alive[c])
    {
      const std::int64_t source = mesh.SourceCell[c];
      const vtkIdType inputCell =
        topology.CellIds[timeline.Piece() ? timeline.Piece()->LocalCell(source) : source];
      toCells->InsertNextId(fromCells->GetNumberOfIds());
      fromCells->InsertNextId(inputCell);
      sourceCell->InsertNextValue(inputCell);
      fragment->InsertNextValue(this->Built.Fragments[c]);
    }
  }
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(input->GetCellData(), numberOfCells);
  outCD->CopyData(input->GetCellData(), fromCells, toCells);
  outCD->AddArray(sourceCell);
  outCD->AddArray(fragment);
}

void TearOutput::WriteEvents(const TearTimeline& timeline,
  const MeshTopology& topology,
  vtkUnstructuredGrid* input,
  vtkUnstructuredGrid* output) const
{
  // field data: the input's and the event log
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkDoubleArray> events;
  events->SetName(mgm::vtk::TearEventsName);
  events->SetNumberOfComponents(EventWidth);
  const char* names[EventWidth] = { "Time",
    "Kind",
    "A",
    "B",
    "ParticleI",
    "ParticleJ",
    "Ratio",
    "Frontier",
    "SplitCells",
    "InsertedPoints",
    "DuplicatedPoints" };
  for (int k = 0; k < EventWidth; ++k)
  {
    events->SetComponentName(k, names[k]);
  }
  const std::vector<mgm::TearRecord>& records = timeline.Records();
  events->SetNumberOfTuples(static_cast<vtkIdType>(records.size()));
  double* row = events->GetPointer(0);
  for (const mgm::TearRecord& r : records)
  {
    for (double value : { r.Time,
           static_cast<double>(r.Kind),
           static_cast<double>(r.A),
           static_cast<double>(r.B),
           static_cast<double>(r.ParticleI),
           static_cast<double>(r.ParticleJ),
           r.Ratio,
           static_cast<double>(r.Type),
           static_cast<double>(r.SplitCells),
           static_cast<double>(r.InsertedPoints),
           static_cast<double>(r.DuplicatedPoints) })
    {
      *row++ = value;
    }
  }
  output->GetFieldData()->AddArray(events);
  vtkNew<vtkIdTypeArray> eventCells;
  eventCells->SetName(mgm::vtk::TearEventCellsName);
  eventCells->SetNumberOfComponents(2);
  eventCells->SetComponentName(0, "Event");
  eventCells->SetComponentName(1, "CellId");
  const auto& recordCells = timeline.RecordCells();
  eventCells->SetNumberOfTuples(static_cast<vtkIdType>(recordCells.size()));
  vtkIdType* pair = eventCells->GetPointer(0);
  for (const auto& rc : recordCells)
  {
    *pair++ = static_cast<vtkIdType>(rc.first);
    *pair++ = timeline.Piece() ? rc.second : topology.CellIds[rc.second]; // (a piece: global)
  }
  output->GetFieldData()->AddArray(eventCells);
}

void TearOutput::WriteSurface(const TearTimeline& timeline,
  vtkUnstructuredGrid* output,
  vtkPolyData* surface) const
{
  const mgm::TearingMesh& mesh = timeline.Torn();
  // output 1: the fragments' surfaces
  surface->SetPoints(output->GetPoints());
  surface->SetPolys(this->Built.Surface);
  surface->GetPointData()->ShallowCopy(output->GetPointData());
  vtkNew<vtkIdTypeArray> faceFragment;
  faceFragment->SetName(mgm::vtk::FragmentName);
  vtkNew<vtkUnsignedCharArray> crack;
  crack->SetName(mgm::vtk::CrackFaceName);
  std::vector<std::int64_t> cellOfFace;
  for (std::int64_t f : this->Built.BoundaryFaces)
  {
    const auto cell =
      std::upper_bound(mesh.Cells.CellFaceOffsets.begin(), mesh.Cells.CellFaceOffsets.end(), f) -
      mesh.Cells.CellFaceOffsets.begin() - 1;
    faceFragment->InsertNextValue(this->Built.Fragments[cell]);
    crack->InsertNextValue(mesh.FaceCrack[f]);
  }
  surface->GetCellData()->AddArray(faceFragment);
  surface->GetCellData()->AddArray(crack);
}
} // namespace vtk
} // namespace mgm
