// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMMotionCSV.h"

#include "MGMError.h"
#include "MGMValidation.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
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

std::vector<std::string> SplitFields(const std::string& line, char separator)
{
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;)
  {
    const std::size_t next = line.find(separator, start);
    fields.push_back(Trim(line.substr(start, next - start)));
    if (next == std::string::npos)
    {
      return fields;
    }
    start = next + 1;
  }
}

/// The lines of the whole text, whatever their ending (LF, CR LF or CR alone), without
/// a UTF-8 byte-order mark.
std::vector<std::string> SplitLines(std::istream& input)
{
  std::string text((std::istreambuf_iterator<char>(input)), std::istreambuf_iterator<char>());
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
  {
    text.erase(0, 3);
  }
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
  {
    if (i == text.size() || text[i] == '\n' || text[i] == '\r')
    {
      if (i < text.size() || i > start)
      {
        lines.push_back(text.substr(start, i - start));
      }
      if (i + 1 < text.size() && text[i] == '\r' && text[i + 1] == '\n')
      {
        ++i;
      }
      start = i + 1;
    }
  }
  return lines;
}

/// The separator of a row: a comma, else a semicolon, else a tab.
char Separator(const std::string& row)
{
  for (char c : { ',', ';', '\t' })
  {
    if (row.find(c) != std::string::npos)
    {
      return c;
    }
  }
  return ',';
}

/// A particle id: an integer >= 0, read exactly (never through double), or a number
/// with a zero fraction below 2^53 ("3.0").
bool ParseId(const std::string& field, std::int64_t& id)
{
  if (field.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(field.c_str(), &end, 10);
  if (end == field.c_str() + field.size() && errno != ERANGE)
  {
    id = static_cast<std::int64_t>(value);
    return true;
  }
  end = nullptr;
  const double real = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size() || !(std::fabs(real) < 9007199254740992.0) ||
      std::floor(real) != real)
  {
    return false;
  }
  id = static_cast<std::int64_t>(real);
  return true;
}

bool ParseNumber(const std::string& field, double& value)
{
  // decimal only: strtod's hexadecimal ("0x10", "0x1p3") is no CSV number
  if (field.empty() || field.find_first_of("xXpP") != std::string::npos)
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

/// Column of time, id, x, y, z in a header row; -1 where a name is absent. Throws when
/// two columns name the same role.
const char* const roleNames[5] = { "time", "particle id", "x", "y", "z" };

std::array<int, 5> HeaderColumns(const std::vector<std::string>& names, const std::string& where)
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
    if (role >= 0 && columns[role] >= 0)
    {
      throw Error(where + "columns " + std::to_string(columns[role] + 1) + " ('" +
                  Excerpt(names[columns[role]]) + "') and " + std::to_string(i + 1) + " ('" +
                  Excerpt(names[i]) + "') both name the " + roleNames[role] +
                  "; keep one of them.");
    }
    if (role >= 0)
    {
      columns[role] = static_cast<int>(i);
    }
  }
  return columns;
}
} // namespace

std::vector<MotionFrame> ReadMotionCSV(std::istream& input,
  const std::string& sourceName,
  const std::function<bool(double)>& progress)
{
  std::array<int, 5> columns{ 0, 1, 2, 3, 4 };
  std::size_t width = 5; ///< the fields of a row: the header's, or time, id, x, y, z
  bool header = false;
  bool firstRow = true;
  char separator = ',';
  // time -> (id -> xyz, line of first appearance)
  std::map<double, std::map<std::int64_t, std::pair<std::array<double, 3>, std::size_t>>> rows;
  const std::vector<std::string> lines = SplitLines(input);
  const std::size_t every = std::max<std::size_t>(1, lines.size() / 100); // 1 % of the rows
  for (std::size_t lineNumber = 1; lineNumber <= lines.size(); ++lineNumber)
  {
    if (progress && lineNumber % every == 0 &&
        !progress(static_cast<double>(lineNumber) / static_cast<double>(lines.size())))
    {
      throw Error(sourceName + ": reading was stopped at line " + std::to_string(lineNumber) + ".");
    }
    const std::string trimmed = Trim(lines[lineNumber - 1]);
    if (trimmed.empty() || trimmed[0] == '#')
    {
      continue;
    }
    const std::string where = sourceName + ":" + std::to_string(lineNumber) + ": ";
    if (firstRow)
    {
      separator = Separator(trimmed);
    }
    const std::vector<std::string> fields = SplitFields(trimmed, separator);
    const std::string row = ". The row: '" + Excerpt(trimmed) + "'";
    if (firstRow)
    {
      firstRow = false;
      double unused;
      if (!ParseNumber(fields[0], unused))
      {
        width = fields.size();
        header = true;
        columns = HeaderColumns(fields, where);
        for (int role = 0; role < 5; ++role)
        {
          if (columns[role] < 0)
          {
            throw Error(where + "the header has no " + roleNames[role] +
                        " column; name the columns time (or frame), id, x, y, z, separated by "
                        "commas, semicolons or tabs. The header: '" +
                        Excerpt(trimmed) + "'");
          }
        }
        continue;
      }
    }
    if (fields.size() > width)
    {
      // a trailing separator, or columns the header does not name: not taken for data
      throw Error(where + "the row has " + std::to_string(fields.size()) + " fields, " +
                  (header ? "the header " + std::to_string(width)
                          : std::string("and without a header the rows are time, id, x, y, z")) +
                  (fields.back().empty() ? " (the row ends with a separator: remove it)"
                                         : ": name every column in a header row") +
                  row);
    }
    double values[5];
    std::int64_t id = 0;
    for (int role = 0; role < 5; ++role)
    {
      const std::size_t c = static_cast<std::size_t>(columns[role]);
      if (c >= fields.size())
      {
        throw Error(where + "the row has " + std::to_string(fields.size()) + " fields and no " +
                    roleNames[role] + " (column " + std::to_string(c + 1) +
                    "): each row needs time, id, x, y, z" + row);
      }
      if (role == 1 ? !ParseId(fields[c], id) : !ParseNumber(fields[c], values[role]))
      {
        double number;
        const bool numeric = role == 1 && ParseNumber(fields[c], number);
        throw Error(where + "the " + roleNames[role] + " field '" + Excerpt(fields[c]) +
                    (numeric ? "' is not an integer" : "' is not a number") + row);
      }
    }
    if (!std::isfinite(values[0]))
    {
      throw Error(where + "the time '" + Excerpt(fields[columns[0]]) +
                  "' is not finite; every frame needs a finite time" + row);
    }
    for (int role = 2; role < 5; ++role)
    {
      if (!(std::fabs(values[role]) <= CoordinateLimit))
      {
        throw Error(
          where + "the " + roleNames[role] + " field '" + Excerpt(fields[columns[role]]) +
          (std::isnan(values[role]) || std::isinf(values[role])
              ? "' is not finite"
              : "' is beyond " + Number(CoordinateLimit) + " (squared distances would overflow)") +
          "; give every particle a finite position in the mesh's units" + row);
      }
    }
    if (id < 0)
    {
      throw Error(where + "the particle id " + std::to_string(id) +
                  " is negative; particle ids are integers from 0 (-1 marks no particle in "
                  "the MGM arrays): renumber the particles" +
                  row);
    }
    auto& frame = rows[values[0]];
    auto inserted = frame.emplace(
      id, std::make_pair(std::array<double, 3>{ values[2], values[3], values[4] }, lineNumber));
    if (!inserted.second)
    {
      throw Error(where + "particle " + std::to_string(id) + " appears twice at time " +
                  Excerpt(fields[columns[0]]) + " (first on line " +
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
