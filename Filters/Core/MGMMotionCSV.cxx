// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMMotionCSV.h"

#include "MGMError.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>

namespace mgm
{
namespace
{
std::string Trim(const std::string& s)
{
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
  {
    ++b;
  }
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
  {
    --e;
  }
  return s.substr(b, e - b);
}

std::vector<std::string> SplitFields(const std::string& line)
{
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;)
  {
    const std::size_t comma = line.find(',', start);
    fields.push_back(Trim(line.substr(start, comma - start)));
    if (comma == std::string::npos)
    {
      return fields;
    }
    start = comma + 1;
  }
}

bool ParseNumber(const std::string& field, double& value)
{
  if (field.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno != ERANGE;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(),
    s.end(),
    s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Column of time, id, x, y, z in a header row; -1 where a name is absent.
std::array<int, 5> HeaderColumns(const std::vector<std::string>& names)
{
  std::array<int, 5> columns{ -1, -1, -1, -1, -1 };
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    const std::string n = Lower(names[i]);
    int role = -1;
    if (n == "time" || n == "t" || n == "frame")
    {
      role = 0;
    }
    else if (n == "id" || n == "particle" || n == "particleid" || n == "particle_id")
    {
      role = 1;
    }
    else if (n == "x" || n == "y" || n == "z")
    {
      role = 2 + (n[0] - 'x');
    }
    if (role >= 0 && columns[role] < 0)
    {
      columns[role] = static_cast<int>(i);
    }
  }
  return columns;
}
} // namespace

std::vector<MotionFrame> ReadMotionCSV(std::istream& input, const std::string& sourceName)
{
  static const char* roleNames[5] = { "time", "particle id", "x", "y", "z" };
  std::array<int, 5> columns{ 0, 1, 2, 3, 4 };
  bool firstRow = true;
  // time -> (id -> xyz, line of first appearance)
  std::map<double, std::map<std::int64_t, std::pair<std::array<double, 3>, std::size_t>>> rows;
  std::string line;
  std::size_t lineNumber = 0;
  while (std::getline(input, line))
  {
    ++lineNumber;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#')
    {
      continue;
    }
    const std::vector<std::string> fields = SplitFields(trimmed);
    const std::string where = sourceName + ":" + std::to_string(lineNumber) + ": ";
    if (firstRow)
    {
      firstRow = false;
      double unused;
      if (!ParseNumber(fields[0], unused))
      {
        columns = HeaderColumns(fields);
        for (int role = 0; role < 5; ++role)
        {
          if (columns[role] < 0)
          {
            throw Error(where + "the header has no " + roleNames[role] +
                        " column; name the columns time (or frame), id, x, y, z.");
          }
        }
        continue;
      }
    }
    double values[5];
    for (int role = 0; role < 5; ++role)
    {
      const std::size_t c = static_cast<std::size_t>(columns[role]);
      if (c >= fields.size())
      {
        throw Error(where + "the row has " + std::to_string(fields.size()) + " fields and no " +
                    roleNames[role] + " (column " + std::to_string(c + 1) +
                    "): each row needs time, id, x, y, z. The row: '" + trimmed + "'");
      }
      if (!ParseNumber(fields[c], values[role]))
      {
        throw Error(where + "the " + roleNames[role] + " field '" + fields[c] +
                    "' is not a number. The row: '" + trimmed + "'");
      }
    }
    const double idValue = values[1];
    const auto id = static_cast<std::int64_t>(idValue);
    if (static_cast<double>(id) != idValue)
    {
      throw Error(where + "the particle id '" + fields[columns[1]] + "' is not an integer.");
    }
    auto& frame = rows[values[0]];
    auto inserted = frame.emplace(
      id, std::make_pair(std::array<double, 3>{ values[2], values[3], values[4] }, lineNumber));
    if (!inserted.second)
    {
      throw Error(where + "particle " + std::to_string(id) + " appears twice at time " +
                  fields[columns[0]] + " (first on line " +
                  std::to_string(inserted.first->second.second) +
                  "); give each particle one row per frame.");
    }
  }
  if (rows.empty())
  {
    throw Error(sourceName + ": no particle rows; expected rows of time, id, x, y, z.");
  }
  std::vector<MotionFrame> frames;
  frames.reserve(rows.size());
  for (const auto& timeAndRows : rows)
  {
    MotionFrame frame;
    frame.Time = timeAndRows.first;
    for (const auto& idAndRow : timeAndRows.second)
    {
      frame.Ids.push_back(idAndRow.first);
      frame.Points.insert(
        frame.Points.end(), idAndRow.second.first.begin(), idAndRow.second.first.end());
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}
void WriteMotionCSV(std::ostream& output, const std::vector<MotionFrame>& frames)
{
  char buffer[160];
  output << "time,id,x,y,z\n";
  for (const MotionFrame& frame : frames)
  {
    for (std::size_t i = 0; i < frame.Ids.size(); ++i)
    {
      std::snprintf(buffer,
        sizeof buffer,
        "%.17g,%lld,%.17g,%.17g,%.17g\n",
        frame.Time,
        static_cast<long long>(frame.Ids[i]),
        frame.Points[3 * i],
        frame.Points[3 * i + 1],
        frame.Points[3 * i + 2]);
      output << buffer;
    }
  }
}
} // namespace mgm
