// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMMotionCSV.h
 * @brief Reads a point-based motion (paper 3.1: positions frame by frame) from CSV text.
 *
 * One row per particle and frame: time (or frame), particle id, x, y, z. A first row
 * that is not numeric is a header naming the columns (any order; `time`/`t`/`frame`,
 * `id`/`particle`/`particleid`/`particle_id`, `x`, `y`, `z`, case-insensitive; other
 * columns are ignored); without a header the columns are time, id, x, y, z. Blank rows
 * and rows starting with `#` are skipped. Rows may come in any order; frames are sorted
 * by time, particles by id.
 */
#ifndef MGMMotionCSV_h
#define MGMMotionCSV_h

#include <cstdint>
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
 * malformed row, a missing column, or a particle id given twice in one frame.
 */
std::vector<MotionFrame> ReadMotionCSV(std::istream& input, const std::string& sourceName);

/**
 * Write frames as CSV with a `time,id,x,y,z` header, every number with 17 significant
 * digits, so that ReadMotionCSV gives back exactly the same doubles.
 */
void WriteMotionCSV(std::ostream& output, const std::vector<MotionFrame>& frames);
} // namespace mgm

#endif
