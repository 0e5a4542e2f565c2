// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMStageRecord.h
 * @brief What a stage hands to the next: how the motion map moved the mesh (paper 4.2),
 * so that the tear (4.3) moves the points a tear changes with the same function.
 *
 * One versioned record, written by EncodeMotionRecord and read by DecodeMotionRecord
 * (which checks the version and every value, so no stage casts numbers back into
 * settings blindly). The VTK layer stores the numbers as the one-tuple field array
 * MGM_MotionParameters with the component names of MotionRecordFields. A custom kernel
 * (KernelType::Custom) is a function, not a number: the record says only that it is
 * custom; the kernel object travels beside it (vtkMGMMotionMap::KERNEL()).
 */
#ifndef MGMStageRecord_h
#define MGMStageRecord_h

#include "MGMMotionMap.h"

#include <array>
#include <string>

namespace mgm
{
struct MotionRecord
{
  MotionParameters Parameters;
  bool PreviousReference = false; ///< eq. 2: the previous frame is the reference
  std::string WeightArray;        ///< shape matching's omega array on the particles, or empty
};

constexpr int MotionRecordVersion = 1;
constexpr std::size_t MotionRecordSize = 8;
/// The names of the record's numbers, in order.
extern const std::array<const char*, MotionRecordSize> MotionRecordFields;

/// The record's numbers (the weight array's name is stored beside them).
std::array<double, MotionRecordSize> EncodeMotionRecord(const MotionRecord& record);

/// The record from its numbers; throws mgm::Error naming what is wrong (another version,
/// a value out of range) and what to do.
MotionRecord DecodeMotionRecord(const double* values, std::size_t count);
} // namespace mgm

#endif
