// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMIndexMap.h
 * @brief Point or cell ids to small values, for the region a tear visits (paper 4.3).
 */
#ifndef MGMIndexMap_h
#define MGMIndexMap_h

#include <algorithm>
#include <climits>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

namespace mgm
{
/// (id, value) pairs sorted by id, the values of one id or-ed together.
inline std::vector<std::pair<std::int64_t, int>> OrById(
  std::vector<std::pair<std::int64_t, int>> pairs)
{
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::pair<std::int64_t, int>> result;
  for (const auto& e : pairs)
  {
    if (!result.empty() && result.back().first == e.first)
    {
      result.back().second |= e.second;
    }
    else
    {
      result.push_back(e);
    }
  }
  return result;
}

/**
 * Ids to small values: the values in a dense table indexed by id, which the mesh keeps
 * from one tear to the next (a lookup costs one read; the map resets what it wrote when it
 * goes, so a tear costs its region, not the mesh); the ids in a sorted list, iterated in
 * id order (the order the tear visits points in, so the order new ids are given in). New
 * ids are new points or cells most of the time: appended.
 */
class IndexMap
{
public:
  using Entry = std::pair<std::int64_t, int>;

  /// `table`: one int per id, every entry Absent (grown on demand).
  explicit IndexMap(std::vector<int>& table)
    : Table(table)
  {
  }
  ~IndexMap() { this->Clear(); }
  IndexMap(const IndexMap&) = delete;
  IndexMap& operator=(const IndexMap&) = delete;

  static constexpr int Absent = INT_MIN;

  /// The value of an id, 0 when it has none.
  int Get(std::int64_t id) const
  {
    const int value = this->Lookup(id);
    return value == Absent ? 0 : value;
  }
  bool Has(std::int64_t id) const { return this->Lookup(id) != Absent; }
  void Set(std::int64_t id, int value)
  {
    if (static_cast<std::size_t>(id) >= this->Table.size())
    {
      this->Table.resize(std::max<std::size_t>(id + 1, this->Table.size() * 5 / 4), Absent);
    }
    if (this->Table[id] == Absent)
    {
      if (this->Ids.empty() || this->Ids.back() < id)
      {
        this->Ids.push_back(id);
      }
      else
      {
        this->Ids.insert(std::lower_bound(this->Ids.begin(), this->Ids.end(), id), id);
      }
    }
    this->Table[id] = value;
  }
  /// Add entries of ids not in the map yet, sorted by id, in one pass.
  void Merge(const std::vector<Entry>& sorted)
  {
    std::vector<std::int64_t> ids;
    ids.reserve(sorted.size());
    for (const Entry& e : sorted)
    {
      ids.push_back(e.first);
    }
    const std::size_t before = this->Ids.size();
    this->Ids.insert(this->Ids.end(), ids.begin(), ids.end());
    std::inplace_merge(this->Ids.begin(), this->Ids.begin() + before, this->Ids.end());
    for (const Entry& e : sorted)
    {
      if (static_cast<std::size_t>(e.first) >= this->Table.size())
      {
        this->Table.resize(e.first + 1, Absent);
      }
      this->Table[e.first] = e.second;
    }
  }
  /// The ids in the map, ascending.
  const std::vector<std::int64_t>& Keys() const { return this->Ids; }
  std::size_t Size() const { return this->Ids.size(); }
  void Clear()
  {
    for (std::int64_t id : this->Ids)
    {
      this->Table[id] = Absent;
    }
    this->Ids.clear();
  }

private:
  int Lookup(std::int64_t id) const
  {
    return id >= 0 && static_cast<std::size_t>(id) < this->Table.size() ? this->Table[id] : Absent;
  }
  std::vector<int>& Table;
  std::vector<std::int64_t> Ids;
};
} // namespace mgm

#endif
