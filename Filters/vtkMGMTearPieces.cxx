// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMGMTearPieces.h"

#include "vtkMGMPieces.h"
#include "vtkMGMPipelineHelpers.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExtractCells.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <string>
#include <tuple>
#include <unordered_map>

namespace mgm
{
namespace vtk
{
namespace
{
/// The ids of a piece's points (or cells) as point (cell) data GlobalIds give them.
bool ReadIds(vtkDataArray* array, vtkIdType n, std::vector<long long>& ids)
{
  if (!array || array->GetNumberOfTuples() != n || array->GetNumberOfComponents() != 1)
  {
    return false;
  }
  ids.resize(static_cast<std::size_t>(n));
  if (auto* typed = vtkIdTypeArray::SafeDownCast(array)) // Generate Global Ids' type
  {
    std::copy(typed->GetPointer(0), typed->GetPointer(0) + n, ids.begin());
    return true;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    ids[i] = static_cast<long long>(array->GetTuple1(i));
  }
  return true;
}
} // namespace

std::string GatherWhole(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* piece,
  GatheredMesh& gathered)
{
  // a mesh read whole on one process (empty pieces elsewhere) needs no global ids
  const bool alone = SumOverPieces(controller, piece->GetNumberOfPoints() > 0 ? 1 : 0) <= 1;
  std::vector<long long> ids;
  std::string problem;
  if (piece->GetNumberOfPoints() > 0 && !alone &&
      !ReadIds(piece->GetPointData()->GetGlobalIds(), piece->GetNumberOfPoints(), ids))
  {
    problem = "this piece of a mesh split over processes has no global point ids (point data "
              "GlobalIds): the tear joins the pieces by them; apply GenerateGlobalIds to the "
              "mesh before the stages.";
  }
  problem = AgreeOnProblem(controller, problem);
  if (!problem.empty())
  {
    return problem;
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->AllGather(piece, pieces);
  // the points: every global id once, ascending
  std::vector<std::vector<long long>> pointIds(pieces.size()), cellIds(pieces.size());
  std::vector<vtkUnstructuredGrid*> grids(pieces.size());
  vtkUnstructuredGrid* withPoints = nullptr;
  vtkUnstructuredGrid* withCells = nullptr;
  vtkUnstructuredGrid* withFields = nullptr;
  bool allCellIds = true;
  for (std::size_t r = 0; r < pieces.size(); ++r)
  {
    grids[r] = vtkUnstructuredGrid::SafeDownCast(pieces[r]);
    vtkUnstructuredGrid* g = grids[r];
    if (!g)
    {
      continue;
    }
    if (static_cast<int>(r) != controller->GetLocalProcessId())
    {
      AddBytesReceived(g->GetActualMemorySize() * 1024LL);
    }
    if (alone || !ReadIds(g->GetPointData()->GetGlobalIds(), g->GetNumberOfPoints(), pointIds[r]))
    {
      pointIds[r].resize(static_cast<std::size_t>(g->GetNumberOfPoints()));
      std::iota(pointIds[r].begin(), pointIds[r].end(), 0LL); // the one piece's own numbering
    }
    allCellIds = allCellIds && !alone &&
                 (g->GetNumberOfCells() == 0 ||
                   ReadIds(g->GetCellData()->GetGlobalIds(), g->GetNumberOfCells(), cellIds[r]));
    withPoints = withPoints ? withPoints : (g->GetNumberOfPoints() > 0 ? g : nullptr);
    withCells = withCells ? withCells : (g->GetNumberOfCells() > 0 ? g : nullptr);
    withFields =
      withFields ? withFields : (g->GetFieldData()->GetNumberOfArrays() > 0 ? g : nullptr);
  }
  std::vector<long long>& all = gathered.PointIds;
  all.clear();
  for (const auto& p : pointIds)
  {
    all.insert(all.end(), p.begin(), p.end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::unordered_map<long long, vtkIdType> index;
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    index[all[i]] = static_cast<vtkIdType>(i);
  }
  auto whole = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(all.size()));
  vtkPointData* pd = whole->GetPointData();
  if (withPoints)
  {
    pd->CopyAllocate(withPoints->GetPointData(), static_cast<vtkIdType>(all.size()));
  }
  std::vector<char> placed(all.size(), 0);
  gathered.Placed.assign(grids.size(), {});
  for (std::size_t r = 0; r < grids.size(); ++r)
  {
    for (vtkIdType i = 0; grids[r] && i < grids[r]->GetNumberOfPoints(); ++i)
    {
      const vtkIdType to = index.at(pointIds[r][i]);
      if (!placed[to])
      {
        placed[to] = 1;
        points->SetPoint(to, grids[r]->GetPoint(i));
        pd->CopyData(grids[r]->GetPointData(), i, to);
        gathered.Placed[r].emplace_back(i, to);
      }
    }
  }
  whole->SetPoints(points);
  // the cells: by global id where every piece has them, else by process and index
  std::vector<std::tuple<long long, std::size_t, vtkIdType>> order; // (key, process, cell)
  for (std::size_t r = 0; r < grids.size(); ++r)
  {
    // a ghost cell (a copy of another piece's, vtkGhostType) is taken from its own piece
    vtkUnsignedCharArray* ghosts = grids[r] ? grids[r]->GetCellGhostArray() : nullptr;
    for (vtkIdType c = 0; grids[r] && c < grids[r]->GetNumberOfCells(); ++c)
    {
      if (!ghosts || !(ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL))
      {
        order.emplace_back(allCellIds ? cellIds[r][c] : 0, r, c);
      }
    }
  }
  std::stable_sort(order.begin(), order.end());
  whole->Allocate(static_cast<vtkIdType>(order.size()));
  vtkCellData* cd = whole->GetCellData();
  if (withCells)
  {
    cd->CopyAllocate(withCells->GetCellData(), static_cast<vtkIdType>(order.size()));
  }
  gathered.Origins.clear();
  vtkNew<vtkIdList> cellPoints, faces;
  for (const auto& entry : order)
  {
    vtkUnstructuredGrid* g = grids[std::get<1>(entry)];
    const vtkIdType c = std::get<2>(entry);
    const std::vector<long long>& gids = pointIds[std::get<1>(entry)];
    g->GetCellPoints(c, cellPoints);
    for (vtkIdType k = 0; k < cellPoints->GetNumberOfIds(); ++k)
    {
      cellPoints->SetId(k, index.at(gids[cellPoints->GetId(k)]));
    }
    vtkIdType id;
    if (g->GetCellType(c) == VTK_POLYHEDRON)
    {
      g->GetFaceStream(c, faces); // [faces, (points, ids...) per face]
      const vtkIdType count = faces->GetId(0);
      for (vtkIdType k = 1; k < faces->GetNumberOfIds();)
      {
        const vtkIdType n = faces->GetId(k);
        for (vtkIdType j = k + 1; j <= k + n; ++j)
        {
          faces->SetId(j, index.at(gids[faces->GetId(j)]));
        }
        k += n + 1;
      }
      id = whole->InsertNextCell(VTK_POLYHEDRON,
        cellPoints->GetNumberOfIds(),
        cellPoints->GetPointer(0),
        count,
        faces->GetPointer(1));
    }
    else
    {
      id = whole->InsertNextCell(g->GetCellType(c), cellPoints);
    }
    cd->CopyData(g->GetCellData(), c, id);
    gathered.Origins.push_back(static_cast<int>(std::get<1>(entry)));
  }
  if (withFields)
  {
    whole->GetFieldData()->ShallowCopy(withFields->GetFieldData());
  }
  gathered.Whole = whole;
  gathered.Layout = PieceLayout::Of(piece);
  return std::string();
}

namespace
{
/// A piece's points, cells and parts (a layout without its field data).
PieceLayout PartsOf(vtkUnstructuredGrid* piece)
{
  PieceLayout layout;
  layout.Points = piece->GetNumberOfPoints();
  layout.Cells = piece->GetNumberOfCells();
  auto add = [&](vtkObject* part) { layout.Parts.emplace_back(part, part ? part->GetMTime() : 0); };
  add(piece->GetCells());
  add(piece->GetCellTypesArray());
  add(piece->GetFaces());
  for (vtkDataSetAttributes* data : { static_cast<vtkDataSetAttributes*>(piece->GetPointData()),
         static_cast<vtkDataSetAttributes*>(piece->GetCellData()) })
  {
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = data->GetAbstractArray(a);
      const char* name = array->GetName();
      if (data != piece->GetPointData() || !name || std::string(name) != DisplacementName)
      {
        add(array);
      }
    }
  }
  return layout;
}

/// The same arrays with the same values (a motion map writes its record anew each time).
bool EqualFieldData(vtkFieldData* a, vtkFieldData* b)
{
  if (a->GetNumberOfArrays() != b->GetNumberOfArrays())
  {
    return false;
  }
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetAbstractArray(i);
    vtkAbstractArray* y = b->GetAbstractArray(i);
    if (std::string(x->GetName() ? x->GetName() : "") != (y->GetName() ? y->GetName() : "") ||
        x->GetDataType() != y->GetDataType() || x->GetNumberOfValues() != y->GetNumberOfValues() ||
        x->GetNumberOfComponents() != y->GetNumberOfComponents())
    {
      return false;
    }
    auto* xs = vtkStringArray::SafeDownCast(x);
    auto* ys = vtkStringArray::SafeDownCast(y);
    for (vtkIdType v = 0; xs && ys && v < xs->GetNumberOfValues(); ++v)
    {
      if (xs->GetValue(v) != ys->GetValue(v))
      {
        return false;
      }
    }
    if (!xs && (!vtkDataArray::SafeDownCast(x) ||
                 std::memcmp(x->GetVoidPointer(0),
                   y->GetVoidPointer(0),
                   static_cast<std::size_t>(x->GetNumberOfValues()) * x->GetDataTypeSize()) != 0))
    {
      return false;
    }
  }
  return true;
}
} // namespace

PieceLayout PieceLayout::Of(vtkUnstructuredGrid* piece)
{
  PieceLayout layout = PartsOf(piece);
  layout.Fields = vtkSmartPointer<vtkFieldData>::New();
  layout.Fields->DeepCopy(piece->GetFieldData());
  return layout;
}

bool PieceLayout::Same(vtkUnstructuredGrid* piece) const
{
  const PieceLayout now = PartsOf(piece); // the field data compared in place, not copied
  return this->Points == now.Points && this->Cells == now.Cells && this->Parts == now.Parts &&
         this->Fields && EqualFieldData(this->Fields, piece->GetFieldData());
}

bool RefreshWhole(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* piece,
  GatheredMesh& gathered)
{
  const int me = controller->GetLocalProcessId();
  vtkUnstructuredGrid* whole = gathered.Whole;
  auto* wholePoints = whole ? vtkDoubleArray::SafeDownCast(whole->GetPoints()->GetData()) : nullptr;
  auto* wholeMoves =
    whole ? vtkDoubleArray::SafeDownCast(whole->GetPointData()->GetArray(DisplacementName))
          : nullptr;
  auto* points =
    piece->GetPoints() ? vtkDoubleArray::SafeDownCast(piece->GetPoints()->GetData()) : nullptr;
  auto* moves = vtkDoubleArray::SafeDownCast(piece->GetPointData()->GetArray(DisplacementName));
  const bool ready =
    wholePoints && wholeMoves && gathered.Placed.size() > static_cast<std::size_t>(me) &&
    (piece->GetNumberOfPoints() == 0 || (points && moves)) && gathered.Layout.Same(piece);
  if (SumOverPieces(controller, ready ? 0 : 1) > 0)
  {
    return false;
  }
  // the points this process gave Whole: their positions and displacements
  std::vector<double> mine;
  mine.reserve(6 * gathered.Placed[me].size());
  for (const auto& entry : gathered.Placed[me])
  {
    const double* x = points->GetPointer(3 * entry.first);
    const double* d = moves->GetPointer(3 * entry.first);
    mine.insert(mine.end(), { x[0], x[1], x[2], d[0], d[1], d[2] });
  }
  const std::vector<double> all = AllGatherDoubles(controller, mine);
  double* x = wholePoints->GetPointer(0);
  double* d = wholeMoves->GetPointer(0);
  std::size_t at = 0;
  for (const auto& placed : gathered.Placed)
  {
    for (const auto& entry : placed)
    {
      std::copy(&all[at], &all[at] + 3, x + 3 * entry.second);
      std::copy(&all[at + 3], &all[at + 3] + 3, d + 3 * entry.second);
      at += 6;
    }
  }
  wholePoints->Modified();
  whole->GetPoints()->Modified();
  wholeMoves->Modified();
  whole->Modified();
  return true;
}

void KeepOwnCells(vtkMultiProcessController* controller,
  vtkUnstructuredGrid* torn,
  const GatheredMesh& gathered,
  vtkUnstructuredGrid* piece)
{
  // global ids: the gathered points' own; a point a tear added, one after the largest
  const vtkIdType n = torn->GetNumberOfPoints();
  const auto original = static_cast<vtkIdType>(gathered.PointIds.size());
  const long long next = gathered.PointIds.empty() ? 0 : gathered.PointIds.back() + 1;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalIds");
  ids->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    ids->SetValue(v, v < original ? gathered.PointIds[v] : next + (v - original));
  }
  vtkNew<vtkUnstructuredGrid> labelled;
  labelled->ShallowCopy(torn);
  labelled->GetPointData()->SetGlobalIds(ids);
  const int me = controller->GetLocalProcessId();
  auto* source = vtkIdTypeArray::SafeDownCast(torn->GetCellData()->GetArray(SourceCellIdName));
  vtkNew<vtkIdList> cells;
  for (vtkIdType c = 0; source && c < torn->GetNumberOfCells(); ++c)
  {
    if (gathered.Origins[source->GetValue(c)] == me)
    {
      cells->InsertNextId(c);
    }
  }
  vtkNew<vtkExtractCells> extract;
  extract->SetInputData(labelled);
  extract->SetCellList(cells);
  extract->Update();
  piece->ShallowCopy(extract->GetOutput());
  piece->GetFieldData()->ShallowCopy(torn->GetFieldData());
}
} // namespace vtk
} // namespace mgm
