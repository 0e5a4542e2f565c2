// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMMotionCSV.h
 * @brief Reads a point-based motion (paper 3.1: positions frame by frame) from CSV text.
 *
 * One row per particle and frame: time (or frame), particle id, x, y, z. A first row
 * that is not numeric is a header naming the columns (any order; `time`/`t`/`frame`,
 * `id`/`particle`/`particleid`/`particle_id`, `x`, `y`, `z`, case-insensitive; other
 * columns are ignored); without a header the columns are time, id, x, y, z. Fields are
 * separated by commas, or semicolons, or tabs (the first row's); lines end in LF, CR LF
 * or CR; a UTF-8 byte-order mark is skipped. Blank rows and rows starting with `#` are
 * skipped. Rows may come in any order; frames are sorted by time, particles by id.
 * Times are finite numbers; ids are integers >= 0, read exactly (up to 2^63 - 1).
 */
#ifndef MGMMotionCSV_h
#define MGMMotionCSV_h

#include <cstdint>
#include <functional>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace mgm
{
struct MotionFrame
{
  double Time = 0.0;
  std::vector<std::int64_t> Ids; ///< ascending
  std::vector<double> Points;    ///< xyz interleaved, in the order of Ids
};

/**
 * Parse the whole text. Throws mgm::Error naming `sourceName` and the line number on a
 * malformed row, a missing or repeated column, a time that is not finite, an id that is
 * not an integer >= 0, or a particle id given twice in one frame; quoted input is cut to
 * 80 characters.
 */
std::vector<MotionFrame> ReadMotionCSV(std::istream& input,
  const std::string& sourceName,
  const std::function<bool(double)>& progress = {});

/**
 * Write frames as CSV with a `time,id,x,y,z` header, every number with 17 significant
 * digits, so that ReadMotionCSV gives back exactly the same doubles.
 */
void WriteMotionCSV(std::ostream& output, const std::vector<MotionFrame>& frames);
} // namespace mgm

#endif
