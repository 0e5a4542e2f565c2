// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMValidation.h
 * @brief The checks every stage makes at its boundary, on raw arrays, and the resource
 * limits that keep a parameter from asking for more memory or time than a machine has.
 *
 * Each check returns an empty string when the input is fine, else the message: what is
 * wrong, where (the array, the point, the particle) and what to do. The VTK wrappers
 * report it with vtkErrorMacro and give an empty output. Nothing here throws.
 */
#ifndef MGMValidation_h
#define MGMValidation_h

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mgm
{
/// Coordinates beyond this magnitude are refused: their squared distances overflow double.
constexpr double CoordinateLimit = 1e150;

/// The first point of `xyz` (n points) with a coordinate that is not finite or beyond
/// CoordinateLimit, named `what` + " " + the point's label (`label(i)`).
template<typename Label>
std::string CheckCoordinates(const double* xyz, std::size_t n, Label label);

/// The shortest text of a double that reads back the same (for messages).
std::string Number(double value);

/// `text` cut to at most `length` characters (an ellipsis says so): a message quotes
/// input, never megabytes of it.
std::string Excerpt(const std::string& text, std::size_t length = 80);

/// A named parameter of a stage, for CheckFinite.
using NamedValue = std::pair<const char*, double>;

/// The first parameter that is NaN or infinite, named: "the parameter X is nan: ...".
std::string CheckFinite(std::initializer_list<NamedValue> parameters);

/// An id given as a double (a float ParticleId array, a CSV field): true when it is an
/// integer in [0, 2^63); the id then in `id`.
bool IdFromDouble(double value, std::int64_t& id);

/**
 * Particle ids to indices in the rest particles: `ids` (count values, -1 for none) are
 * particle ids when `indexOfId` is not empty, else rest indices. Writes the indices to
 * `indices`. The message names the first id that is neither -1 nor a rest particle, with
 * `what` (the array's name) and the tuple.
 */
std::string IdsToIndices(const std::int64_t* ids,
  std::size_t count,
  int width,
  const std::unordered_map<std::int64_t, std::int64_t>& indexOfId,
  std::size_t numberOfParticles,
  const std::string& what,
  std::vector<std::int64_t>& indices);

/**
 * Cells given as offsets (numberOfCells + 1) into connectivity: every point id in
 * [0, numberOfPoints). The message names the first cell that refers to another point.
 */
std::string CheckConnectivity(const std::int64_t* offsets,
  std::size_t numberOfCells,
  const std::int64_t* connectivity,
  std::size_t connectivitySize,
  std::size_t numberOfPoints);

/**
 * Empty when `path` names a regular file that fits MemoryLimitBytes(), else the message
 * (`what`: "the motion file", ...): a FIFO, a device or a socket would never end or block
 * the reading, a directory is no file, a larger file would not fit.
 */
std::string CheckReadableFile(const std::string& path, const std::string& what);

/// The memory any one allocation that grows with a parameter may take: 4 GiB, or the
/// environment variable MGM_MEMORY_LIMIT_MIB (MiB) when it is set.
double MemoryLimitBytes();

/// The work (integration steps x (masses + links + 10)) one simulation may take: 2e9
/// (a few minutes at most on one core), or the environment variable MGM_WORK_LIMIT.
double WorkLimit();

/**
 * Empty when `bytes` is within MemoryLimitBytes(), else the message: `what` would take
 * about `bytes`; what to change (`remedy`), and how to raise the limit.
 */
std::string CheckMemory(double bytes, const std::string& what, const std::string& remedy);

// ---------------------------------------------------------------------------------------

template<typename Label>
std::string CheckCoordinates(const double* xyz, std::size_t n, Label label)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* p = xyz + 3 * i;
    for (int c = 0; c < 3; ++c)
    {
      if (!(std::fabs(p[c]) <= CoordinateLimit))
      {
        const std::string position =
          "(" + Number(p[0]) + ", " + Number(p[1]) + ", " + Number(p[2]) + ")";
        return std::isfinite(p[c]) ? label(i) + " has a coordinate beyond 1e150 " + position +
                                       ": squared distances would overflow; rescale the data."
                                   : label(i) + " has a non-finite position " + position +
                                       "; remove it or fix the data.";
      }
    }
  }
  return std::string();
}
} // namespace mgm

#endif
