// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMValidation.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace mgm
{
namespace
{
double EnvironmentOr(const char* name, double fallback)
{
  const char* text = std::getenv(name);
  if (!text || !*text)
  {
    return fallback;
  }
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  return end && *end == '\0' && value > 0 && std::isfinite(value) ? value : fallback;
}
} // namespace

std::string Number(double value)
{
  char buffer[32];
  for (int digits = 6; digits <= 17; ++digits)
  {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value || value != value)
    {
      break;
    }
  }
  return buffer;
}

std::string Excerpt(const std::string& text, std::size_t length)
{
  return text.size() <= length
           ? text
           : text.substr(0, length) + "... (" + std::to_string(text.size()) + " characters)";
}

std::string CheckFinite(std::initializer_list<NamedValue> parameters)
{
  for (const NamedValue& p : parameters)
  {
    if (!std::isfinite(p.second))
    {
      return std::string("the parameter ") + p.first + " is " + Number(p.second) +
             ": give it a finite value.";
    }
  }
  return std::string();
}

bool IdFromDouble(double value, std::int64_t& id)
{
  // 2^63 is exact in double; every double below it that is an integer converts exactly
  if (!(value >= 0.0 && value < 9223372036854775808.0) || std::floor(value) != value)
  {
    return false;
  }
  id = static_cast<std::int64_t>(value);
  return true;
}

std::string IdsToIndices(const std::int64_t* ids,
  std::size_t count,
  int width,
  const std::unordered_map<std::int64_t, std::int64_t>& indexOfId,
  std::size_t numberOfParticles,
  const std::string& what,
  std::vector<std::int64_t>& indices)
{
  indices.resize(count);
  const bool byId = !indexOfId.empty();
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::int64_t id = ids[i];
    std::int64_t index = -1;
    if (id >= 0)
    {
      if (byId)
      {
        const auto found = indexOfId.find(id);
        index = found == indexOfId.end() ? -1 : found->second;
      }
      else
      {
        index = static_cast<std::size_t>(id) < numberOfParticles ? id : -1;
      }
    }
    if (index < 0 && id != -1)
    {
      return what + " names particle " + std::to_string(id) + " (tuple " +
             std::to_string(i / static_cast<std::size_t>(width)) + ", component " +
             std::to_string(i % static_cast<std::size_t>(width)) + "), which is not among the " +
             std::to_string(numberOfParticles) +
             " rest particles (-1 marks no particle): flood again from these particles, or "
             "connect the particles the association was made with.";
    }
    indices[i] = index;
  }
  return std::string();
}

std::string CheckConnectivity(const std::int64_t* offsets,
  std::size_t numberOfCells,
  const std::int64_t* connectivity,
  std::size_t connectivitySize,
  std::size_t numberOfPoints)
{
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    const std::int64_t begin = offsets[c], end = offsets[c + 1];
    if (begin < 0 || end < begin || static_cast<std::size_t>(end) > connectivitySize)
    {
      return "the mesh's cell " + std::to_string(c) +
             " has broken offsets into the connectivity; rebuild the cells.";
    }
    for (std::int64_t k = begin; k < end; ++k)
    {
      const std::int64_t id = connectivity[k];
      if (id < 0 || static_cast<std::size_t>(id) >= numberOfPoints)
      {
        return "the mesh's cell " + std::to_string(c) + " refers to point " + std::to_string(id) +
               " but the mesh has " + std::to_string(numberOfPoints) +
               " points; fix the cells (point ids are 0-based).";
      }
    }
  }
  return std::string();
}

std::string CheckReadableFile(const std::string& path, const std::string& what)
{
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  const std::string quoted = "'" + Excerpt(path, 200) + "'";
  if (error || !std::filesystem::exists(status))
  {
    return ""; // (the opening says that it cannot be opened, and where it looked)
  }
  if (std::filesystem::is_directory(status))
  {
    return "cannot read " + what + " " + quoted + ": it is a directory; name a file in it.";
  }
  if (!std::filesystem::is_regular_file(status))
  {
    return "cannot read " + what + " " + quoted +
           ": it is not a regular file (a pipe, a device or a socket, which may never end); "
           "copy what it gives into a file and name that.";
  }
  const auto bytes = std::filesystem::file_size(path, error);
  if (!error && static_cast<double>(bytes) > MemoryLimitBytes())
  {
    return CheckMemory(static_cast<double>(bytes), what + " " + quoted, "split it");
  }
  return "";
}

double MemoryLimitBytes()
{
  return EnvironmentOr("MGM_MEMORY_LIMIT_MIB", 4096.0) * 1024.0 * 1024.0;
}

double WorkLimit()
{
  return EnvironmentOr("MGM_WORK_LIMIT", 2e9);
}

std::string CheckMemory(double bytes, const std::string& what, const std::string& remedy)
{
  const double limit = MemoryLimitBytes();
  if (bytes <= limit)
  {
    return std::string();
  }
  char figures[96];
  std::snprintf(figures,
    sizeof figures,
    "about %.3g MiB, past the limit of %.0f MiB",
    bytes / 1048576.0,
    limit / 1048576.0);
  return what + " would take " + figures + ": " + remedy +
         " (or raise the limit with the environment variable MGM_MEMORY_LIMIT_MIB).";
}
} // namespace mgm
