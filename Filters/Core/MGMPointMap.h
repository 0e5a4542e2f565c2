// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMPointMap.h
 * @brief A small map from point ids to values for the region a tear visits (paper 4.3).
 */
#ifndef MGMPointMap_h
#define MGMPointMap_h

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

namespace mgm
{
/// Point ids to small values in a sorted vector: iteration in id order (the order the
/// tear visits points in, so the order new ids are given in) and lookups without a tree
/// node per entry. New keys are new points most of the time: appended.
class PointMap
{
public:
  using Entry = std::pair<std::int64_t, int>;
  /// From (point, bits) pairs in any order, the bits of a point or-ed together.
  static PointMap OrOf(std::vector<Entry> pairs)
  {
    std::sort(pairs.begin(), pairs.end());
    PointMap map;
    for (const Entry& e : pairs)
    {
      if (!map.Entries.empty() && map.Entries.back().first == e.first)
      {
        map.Entries.back().second |= e.second;
      }
      else
      {
        map.Entries.push_back(e);
      }
    }
    return map;
  }
  /// Add entries of keys not in the map yet, sorted, in one pass.
  void Merge(const std::vector<Entry>& sorted)
  {
    std::vector<Entry> both;
    both.reserve(this->Entries.size() + sorted.size());
    std::merge(this->Entries.begin(),
      this->Entries.end(),
      sorted.begin(),
      sorted.end(),
      std::back_inserter(both));
    this->Entries.swap(both);
  }
  int& operator[](std::int64_t key)
  {
    auto at = LowerBound(this->Entries, key);
    if (at == this->Entries.end() || at->first != key)
    {
      at = this->Entries.insert(at, Entry(key, 0));
    }
    return at->second;
  }
  /// The value of a point, 0 when it has none.
  int Get(std::int64_t key) const
  {
    const auto at = LowerBound(this->Entries, key);
    return at != this->Entries.end() && at->first == key ? at->second : 0;
  }
  bool Has(std::int64_t key) const
  {
    const auto at = LowerBound(this->Entries, key);
    return at != this->Entries.end() && at->first == key;
  }
  std::vector<Entry>::iterator begin() { return this->Entries.begin(); }
  std::vector<Entry>::iterator end() { return this->Entries.end(); }
  std::vector<Entry>::const_iterator begin() const { return this->Entries.begin(); }
  std::vector<Entry>::const_iterator end() const { return this->Entries.end(); }

private:
  std::vector<Entry> Entries;
  template<typename Vector>
  static auto LowerBound(Vector& entries, std::int64_t key) -> decltype(entries.begin())
  {
    if (!entries.empty() && entries.back().first < key)
    {
      return entries.end();
    }
    return std::lower_bound(entries.begin(),
      entries.end(),
      key,
      [](const Entry& e, std::int64_t k) { return e.first < k; });
  }
};
} // namespace mgm

#endif
