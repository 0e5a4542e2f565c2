// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMStageRecord.h"

#include "MGMError.h"
#include "MGMValidation.h"

#include <cmath>

namespace mgm
{
const std::array<const char*, MotionRecordSize> MotionRecordFields = { "Version",
  "Method",
  "Kernel",
  "ShapeParameter",
  "PolynomialTerm",
  "ShapeMatchingMode",
  "Beta",
  "PreviousReference" };

std::array<double, MotionRecordSize> EncodeMotionRecord(const MotionRecord& record)
{
  const MotionParameters& p = record.Parameters;
  return { static_cast<double>(MotionRecordVersion),
    static_cast<double>(p.Method),
    static_cast<double>(p.Kernel.Type),
    p.Kernel.Shape,
    p.AffineTerm ? 1.0 : 0.0,
    static_cast<double>(p.Mode),
    p.Beta,
    record.PreviousReference ? 1.0 : 0.0 };
}

namespace
{
/// The value of field k as an integer in [0, last], or an error.
int Choice(const double* v, std::size_t k, int last)
{
  const double x = v[k];
  if (!(x >= 0.0 && x <= last && x == std::floor(x)))
  {
    throw Error(std::string("the motion record's ") + MotionRecordFields[k] + " is " + Number(x) +
                ", not one of 0.." + std::to_string(last) +
                ": the input's MGM_MotionParameters were not written by MGM Motion Map; connect "
                "its output.");
  }
  return static_cast<int>(x);
}
} // namespace

MotionRecord DecodeMotionRecord(const double* v, std::size_t count)
{
  if (count != MotionRecordSize || v[0] != MotionRecordVersion)
  {
    throw Error("the input's MGM_MotionParameters hold " + std::to_string(count) +
                " values of version " + (count > 0 ? Number(v[0]) : std::string("none")) +
                "; this MGM reads version " + std::to_string(MotionRecordVersion) + " (" +
                std::to_string(MotionRecordSize) +
                " values): run MGM Motion Map again with this version.");
  }
  MotionRecord record;
  MotionParameters& p = record.Parameters;
  p.Method = static_cast<MotionMethod>(Choice(v, 1, static_cast<int>(MotionMethod::ShapeMatching)));
  p.Kernel.Type = static_cast<KernelType>(Choice(v, 2, static_cast<int>(KernelType::Custom)));
  p.Kernel.Shape = v[3];
  p.AffineTerm = Choice(v, 4, 1) == 1;
  p.Mode =
    static_cast<ShapeMatchingMode>(Choice(v, 5, static_cast<int>(ShapeMatchingMode::Quadratic)));
  p.Beta = v[6];
  record.PreviousReference = Choice(v, 7, 1) == 1;
  const std::string problem =
    CheckFinite({ { "ShapeParameter", p.Kernel.Shape }, { "Beta", p.Beta } });
  if (!problem.empty() || !(p.Beta >= 0.0 && p.Beta <= 1.0))
  {
    throw Error("the motion record's " +
                (problem.empty() ? "Beta is " + Number(p.Beta) + ", not in [0, 1]" : problem) +
                ": connect the output of MGM Motion Map.");
  }
  return record;
}
} // namespace mgm
