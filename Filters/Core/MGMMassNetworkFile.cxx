// SPDX-License-Identifier: GPL-3.0-or-later
// The text format of a mass-interaction network (MGMMassInteraction.h): mass, link,
// gravity and floor lines, read with every value checked and the line quoted on error.
#include "MGMError.h"
#include "MGMMassInteraction.h"
#include "MGMValidation.h"

#include <cmath>
#include <istream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace mgm
{
MassNetwork ReadMassNetwork(std::istream& stream, const std::string& sourceName)
{
  // lines end in LF, CR LF or CR (old Mac files); a UTF-8 byte order mark is not text
  std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
  {
    text.erase(0, 3);
  }
  std::string lines;
  lines.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    if (text[i] != '\r')
    {
      lines += text[i];
    }
    else if (i + 1 == text.size() || text[i + 1] != '\n')
    {
      lines += '\n'; // a CR alone ends a line; before an LF it is dropped
    }
  }
  text.swap(lines);
  std::istringstream input(text);
  MassNetwork network;
  std::string line;
  std::size_t lineNumber = 0;
  bool anyDrive = false;
  std::vector<int> fixed;
  while (std::getline(input, line))
  {
    ++lineNumber;
    const std::size_t hash = line.find('#');
    std::istringstream fields(line.substr(0, hash));
    std::string keyword;
    if (!(fields >> keyword))
    {
      continue;
    }
    const std::string where = sourceName + ":" + std::to_string(lineNumber) + ": ";
    std::vector<double> values;
    std::string word, extra;
    while (fields >> word)
    {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() + word.size())
      {
        values.push_back(v);
      }
      else
      {
        extra = word;
        break;
      }
    }
    auto need = [&](std::size_t low, std::size_t high, const char* form)
    {
      if (values.size() < low || values.size() > high ||
          (!extra.empty() && !(keyword == "mass" && extra == "fixed")))
      {
        throw Error(where + "expected '" + form + "', got '" + Excerpt(line) + "'");
      }
    };
    if (keyword == "mass")
    {
      need(4, 4, "mass X Y Z M [fixed]");
      network.Positions.insert(network.Positions.end(), values.begin(), values.begin() + 3);
      network.Masses.push_back(values[3]);
      fixed.push_back(extra == "fixed" ? 0 : -1);
      anyDrive = anyDrive || extra == "fixed";
    }
    else if (keyword == "link")
    {
      need(4, 7, "link A B STIFFNESS DAMPING [REST_LENGTH [BREAKING_ELONGATION [PLASTIC_YIELD]]]");
      MassLink l;
      if (!IdFromDouble(values[0], l.A) || !IdFromDouble(values[1], l.B))
      {
        throw Error(
          where + "link ends must be mass numbers (integers from 0), got '" + Excerpt(line) + "'");
      }
      l.Stiffness = values[2];
      l.Damping = values[3];
      l.RestLength = values.size() > 4 ? values[4] : -1.0;
      if (l.RestLength < 0.0 && l.RestLength != -1.0)
      {
        throw Error(where + "the rest length " + Number(l.RestLength) +
                    " is negative; give a length >= 0, or -1 for the initial distance.");
      }
      l.BreakingElongation = values.size() > 5 ? values[5] : 0.0;
      l.PlasticYield = values.size() > 6 ? values[6] : 0.0;
      network.Links.push_back(l);
    }
    else if (keyword == "gravity")
    {
      need(3, 3, "gravity GX GY GZ");
      std::copy(values.begin(), values.end(), network.Gravity);
    }
    else if (keyword == "floor")
    {
      need(1, 3, "floor HEIGHT [STIFFNESS [DAMPING]]");
      network.Floor = true;
      network.FloorHeight = values[0];
      network.FloorStiffness = values.size() > 1 ? values[1] : network.FloorStiffness;
      network.FloorDamping = values.size() > 2 ? values[2] : network.FloorDamping;
    }
    else if (keyword == "contact")
    {
      need(2, 3, "contact DISTANCE STIFFNESS [DAMPING]");
      network.Contact = { values[0], values[1], values.size() > 2 ? values[2] : 0.0 };
    }
    else
    {
      throw Error(where + "unknown item '" + Excerpt(keyword) +
                  "'; the items are mass, link, gravity, floor, contact.");
    }
  }
  if (anyDrive)
  {
    network.DriveOfMass = fixed;
    network.Drives.assign(1, MassDrive());
  }
  return network;
}
} // namespace mgm
