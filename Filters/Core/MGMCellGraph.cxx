// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMCellGraph.h"

#include "MGMError.h"
#include "MGMUnsew.h" // FaceKey

#include <omp.h>

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <utility>

namespace mgm
{
namespace
{
using Pair = std::pair<std::int64_t, std::int64_t>;

/// Compressed rows from undirected pairs, counted then placed (a counting sort, no list
/// of pairs needed): emit(begin, end, visit) calls visit(a, b) for every pair of items
/// [begin, end), listed once or more, either way round; it is called twice per item range.
/// Threads take contiguous ranges of items, each with its own counts, and place their
/// pairs after those of the threads before them; rows come out sorted, without repeats,
/// the same for any number of threads. The rows with their repeats are held as `Index`
/// (32 bits where the nodes allow: half the memory traffic and the pages to touch).
template<typename Index, typename Emit>
Graph CompressedRowsOf(std::size_t numberOfNodes, std::size_t numberOfItems, Emit emit)
{
  Graph graph;
  std::vector<std::int64_t>& offsets = graph.Offsets;
  offsets.assign(numberOfNodes + 1, 0);
  const int threads = numberOfItems > 16384 ? std::max(1, omp_get_max_threads()) : 1;
  auto range = [numberOfItems](int t, int count)
  { return std::make_pair(numberOfItems * t / count, numberOfItems * (t + 1) / count); };
  std::vector<std::vector<std::int64_t>> counts(threads);
  int parts = 1; // the item ranges: as many as the first region had threads
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    parts = omp_get_num_threads();
    // (the implicit barrier of single: every thread knows parts)
    for (int t = omp_get_thread_num(); t < parts; t += omp_get_num_threads())
    {
      std::vector<std::int64_t>& mine = counts[t];
      mine.assign(numberOfNodes, 0);
      const auto items = range(t, parts);
      emit(items.first,
        items.second,
        [&](std::int64_t a, std::int64_t b)
        {
          ++mine[a];
          ++mine[b];
        });
    }
  }
  // the rows' starts; each range's counts become its cursors in every row
  for (std::size_t n = 0; n < numberOfNodes; ++n)
  {
    std::int64_t at = offsets[n];
    for (int t = 0; t < parts; ++t)
    {
      const std::int64_t c = counts[t][n];
      counts[t][n] = at;
      at += c;
    }
    offsets[n + 1] = at;
  }
  std::vector<Index> targets(offsets.back());
#pragma omp parallel num_threads(parts)
  for (int t = omp_get_thread_num(); t < parts; t += omp_get_num_threads())
  {
    std::vector<std::int64_t>& cursor = counts[t];
    const auto items = range(t, parts);
    emit(items.first,
      items.second,
      [&](std::int64_t a, std::int64_t b)
      {
        targets[cursor[a]++] = static_cast<Index>(b);
        targets[cursor[b]++] = static_cast<Index>(a);
      });
  }
  counts.clear();
  // each row without its repeats (a mark of the last row that saw a target), sorted, in
  // place: rows in parallel (each thread its own marks), then copied out
  const auto rows = static_cast<std::int64_t>(numberOfNodes);
  std::vector<std::int64_t> kept(numberOfNodes + 1, 0);
#pragma omp parallel if (rows > 4096)
  {
    std::vector<Index> seenBy(numberOfNodes, static_cast<Index>(-1));
#pragma omp for schedule(static)
    for (std::int64_t n = 0; n < rows; ++n)
    {
      const std::int64_t begin = offsets[n], end = offsets[n + 1];
      std::int64_t write = begin;
      for (std::int64_t i = begin; i < end; ++i)
      {
        const Index t = targets[i];
        if (seenBy[t] != static_cast<Index>(n))
        {
          seenBy[t] = static_cast<Index>(n);
          targets[write++] = t;
        }
      }
      std::sort(targets.begin() + begin, targets.begin() + write);
      kept[n + 1] = write - begin;
    }
  }
  std::vector<std::int64_t> starts(offsets); // the rows' starts in `targets`
  for (std::size_t n = 0; n < numberOfNodes; ++n)
  {
    offsets[n + 1] = offsets[n] + kept[n + 1];
  }
  graph.Targets.resize(static_cast<std::size_t>(offsets[numberOfNodes]));
#pragma omp parallel for schedule(static) if (rows > 4096)
  for (std::int64_t n = 0; n < rows; ++n)
  {
    std::copy(targets.begin() + starts[n],
      targets.begin() + starts[n] + kept[n + 1],
      graph.Targets.begin() + offsets[n]);
  }
  return graph;
}

template<typename Emit>
Graph CompressedRows(std::size_t numberOfNodes, std::size_t numberOfItems, Emit emit)
{
  if (numberOfNodes < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    return CompressedRowsOf<std::int32_t>(numberOfNodes, numberOfItems, emit);
  }
  return CompressedRowsOf<std::int64_t>(numberOfNodes, numberOfItems, emit);
}

Graph FromPairs(std::size_t numberOfNodes, const std::vector<Pair>& pairs)
{
  return CompressedRows(numberOfNodes,
    pairs.size(),
    [&](std::size_t begin, std::size_t end, auto visit)
    {
      for (std::size_t p = begin; p < end; ++p)
      {
        visit(pairs[p].first, pairs[p].second);
      }
    });
}

void AllPairs(const std::vector<std::int64_t>& items, std::vector<Pair>& pairs)
{
  for (std::size_t a = 0; a < items.size(); ++a)
  {
    for (std::size_t b = a + 1; b < items.size(); ++b)
    {
      if (items[a] != items[b])
      {
        pairs.emplace_back(items[a], items[b]);
      }
    }
  }
}

/// Each cell's items (edges, faces as sorted keys), then cells sharing an item become pairs.
template<typename Key, typename KeysOfCell>
std::vector<Pair> CellsSharing(const VolumeCells& cells, KeysOfCell keysOf)
{
  std::vector<std::pair<Key, std::int64_t>> records;
  std::vector<Key> keys;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    keys.clear();
    keysOf(c, keys);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (const Key& k : keys)
    {
      records.emplace_back(k, static_cast<std::int64_t>(c));
    }
  }
  std::sort(records.begin(), records.end());
  std::vector<Pair> pairs;
  std::vector<std::int64_t> group;
  for (std::size_t r = 0; r < records.size();)
  {
    std::size_t end = r;
    group.clear();
    while (end < records.size() && records[end].first == records[r].first)
    {
      group.push_back(records[end++].second);
    }
    AllPairs(group, pairs);
    r = end;
  }
  return pairs;
}

/// Visit the edges (sides of the faces) of cell c as ordered pairs (low, high).
template<typename Visit>
void ForEachEdge(const VolumeCells& cells, std::size_t c, Visit visit)
{
  for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
  {
    const std::int64_t begin = cells.FaceOffsets[f], end = cells.FaceOffsets[f + 1];
    for (std::int64_t i = begin; i < end; ++i)
    {
      const std::int64_t a = cells.FacePoints[i];
      const std::int64_t b = cells.FacePoints[i + 1 < end ? i + 1 : begin];
      if (a != b)
      {
        visit(std::min(a, b), std::max(a, b));
      }
    }
  }
}

} // namespace

/// A face's key: its three smallest point ids (enough to tell faces of a conforming mesh apart).
std::array<std::int64_t, 3> FaceKey(const VolumeCells& cells, std::int64_t f)
{
  // the three smallest distinct ids, ascending, -1 padded (no allocation: called per face)
  std::array<std::int64_t, 3> key{ -1, -1, -1 };
  int n = 0;
  for (std::int64_t k = cells.FaceOffsets[f]; k < cells.FaceOffsets[f + 1]; ++k)
  {
    const std::int64_t id = cells.FacePoints[k];
    if (std::find(key.begin(), key.begin() + n, id) != key.begin() + n || (n == 3 && id > key[2]))
    {
      continue;
    }
    int at = n < 3 ? n++ : 2;
    for (; at > 0 && key[at - 1] > id; --at)
    {
      key[at] = key[at - 1];
    }
    key[at] = id;
  }
  return key;
}

std::vector<std::int64_t> VolumeCells::CellPoints(std::size_t c) const
{
  std::vector<std::int64_t> ids;
  this->CellPoints(c, ids);
  return ids;
}

void VolumeCells::CellPoints(std::size_t c, std::vector<std::int64_t>& ids) const
{
  const std::int64_t f0 = CellFaceOffsets[c], f1 = CellFaceOffsets[c + 1];
  std::int64_t tetrahedron[4];
  if (f1 - f0 == 4 && FaceOffsets[f1] - FaceOffsets[f0] == 12 &&
      TetrahedronPoints(&FacePoints[FaceOffsets[f0]], tetrahedron))
  {
    // four ids in order by a sorting network (std::sort's set-up costs more)
    auto order = [&](int a, int b)
    {
      if (tetrahedron[b] < tetrahedron[a])
      {
        std::swap(tetrahedron[a], tetrahedron[b]);
      }
    };
    order(0, 1);
    order(2, 3);
    order(0, 2);
    order(1, 3);
    order(1, 2);
    ids.assign(tetrahedron, tetrahedron + 4);
    return;
  }
  ids.assign(FacePoints.begin() + FaceOffsets[CellFaceOffsets[c]],
    FacePoints.begin() + FaceOffsets[CellFaceOffsets[c + 1]]);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

Graph BuildCellGraph(const VolumeCells& cells, int nodeDimension, int arcDimension)
{
  std::vector<Pair> pairs;
  if (nodeDimension == 0 && arcDimension == 1)
  {
    // the sides of every face, each edge once per cell (two faces share it), straight
    // into compressed rows
    return CompressedRows(cells.NumberOfPoints,
      cells.NumberOfCells(),
      [&](std::size_t begin, std::size_t end, auto visit)
      {
        std::vector<Pair> edges;
        for (std::size_t c = begin; c < end; ++c)
        {
          const std::int64_t f0 = cells.CellFaceOffsets[c], f1 = cells.CellFaceOffsets[c + 1];
          const std::int64_t p0 = cells.FaceOffsets[f0];
          std::int64_t q[4];
          if (f1 - f0 == 4 && cells.FaceOffsets[f1] - p0 == 12 &&
              TetrahedronPoints(&cells.FacePoints[p0], q))
          {
            // a tetrahedron: its edges are the six pairs of its four points
            for (int i = 0; i < 4; ++i)
            {
              for (int j = i + 1; j < 4; ++j)
              {
                visit(std::min(q[i], q[j]), std::max(q[i], q[j]));
              }
            }
            continue;
          }
          edges.clear();
          ForEachEdge(cells,
            c,
            [&](std::int64_t a, std::int64_t b)
            {
              if (std::find(edges.begin(), edges.end(), Pair(a, b)) == edges.end())
              {
                edges.emplace_back(a, b);
              }
            });
          for (const Pair& e : edges)
          {
            visit(e.first, e.second);
          }
        }
      });
  }
  if (nodeDimension == 0 && (arcDimension == 2 || arcDimension == 3))
  {
    std::vector<std::int64_t> ids;
    for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
    {
      if (arcDimension == 3)
      {
        AllPairs(cells.CellPoints(c), pairs);
        continue;
      }
      for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
      {
        ids.assign(cells.FacePoints.begin() + cells.FaceOffsets[f],
          cells.FacePoints.begin() + cells.FaceOffsets[f + 1]);
        AllPairs(ids, pairs);
      }
    }
    return FromPairs(cells.NumberOfPoints, pairs);
  }
  if (nodeDimension == 3 && arcDimension == 0)
  {
    pairs = CellsSharing<std::int64_t>(
      cells, [&](std::size_t c, std::vector<std::int64_t>& keys) { keys = cells.CellPoints(c); });
    return FromPairs(cells.NumberOfCells(), pairs);
  }
  if (nodeDimension == 3 && arcDimension == 1)
  {
    pairs = CellsSharing<Pair>(cells,
      [&](std::size_t c, std::vector<Pair>& keys)
      { ForEachEdge(cells, c, [&](std::int64_t a, std::int64_t b) { keys.emplace_back(a, b); }); });
    return FromPairs(cells.NumberOfCells(), pairs);
  }
  if (nodeDimension == 3 && arcDimension == 2)
  {
    pairs = CellsSharing<std::array<std::int64_t, 3>>(cells,
      [&](std::size_t c, std::vector<std::array<std::int64_t, 3>>& keys)
      {
        for (std::int64_t f = cells.CellFaceOffsets[c]; f < cells.CellFaceOffsets[c + 1]; ++f)
        {
          keys.push_back(FaceKey(cells, f));
        }
      });
    return FromPairs(cells.NumberOfCells(), pairs);
  }
  throw Error("nodes of dimension " + std::to_string(nodeDimension) + " with arcs of dimension " +
              std::to_string(arcDimension) +
              " is not a graph of the paper: vertex nodes (0) take arcs 1 (edges), 2 (faces) or 3 "
              "(volumes); volume nodes (3) take arcs 0 (vertices), 1 (edges) or 2 (faces).");
}

std::vector<std::int64_t> ConnectedComponents(const Graph& graph, std::int64_t& numberOfComponents)
{
  const std::size_t n = graph.NumberOfNodes();
  std::vector<std::int64_t> label(n, -1), stack;
  numberOfComponents = 0;
  for (std::size_t start = 0; start < n; ++start)
  {
    if (label[start] >= 0)
    {
      continue;
    }
    label[start] = numberOfComponents;
    stack.assign(1, static_cast<std::int64_t>(start));
    while (!stack.empty())
    {
      const std::int64_t v = stack.back();
      stack.pop_back();
      for (std::int64_t a = graph.Offsets[v]; a < graph.Offsets[v + 1]; ++a)
      {
        if (label[graph.Targets[a]] < 0)
        {
          label[graph.Targets[a]] = numberOfComponents;
          stack.push_back(graph.Targets[a]);
        }
      }
    }
    ++numberOfComponents;
  }
  return label;
}
} // namespace mgm
