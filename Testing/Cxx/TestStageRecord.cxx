// SPDX-License-Identifier: GPL-3.0-or-later
// The hand-off between the motion map and the tear (MGMStageRecord): every setting comes
// back as it went in; another version, a setting out of range or a non-finite number is
// refused with a message instead of being cast into a setting.
#include "MGMError.h"
#include "MGMStageRecord.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(StageRecord, EverySettingComesBack)
{
  for (int method = 0; method <= static_cast<int>(mgm::MotionMethod::ShapeMatching); ++method)
    for (int kernel = 0; kernel <= static_cast<int>(mgm::KernelType::Custom); ++kernel)
      for (int mode = 0; mode <= static_cast<int>(mgm::ShapeMatchingMode::Quadratic); ++mode)
        for (bool flag : { false, true })
        {
          mgm::MotionRecord in;
          in.Parameters.Method = static_cast<mgm::MotionMethod>(method);
          in.Parameters.Kernel.Type = static_cast<mgm::KernelType>(kernel);
          in.Parameters.Kernel.Shape = 0.25 + kernel;
          in.Parameters.AffineTerm = flag;
          in.Parameters.Mode = static_cast<mgm::ShapeMatchingMode>(mode);
          in.Parameters.Beta = 0.1 * mode;
          in.PreviousReference = !flag;
          const auto numbers = mgm::EncodeMotionRecord(in);
          EXPECT_EQ(numbers[0], mgm::MotionRecordVersion);
          const mgm::MotionRecord out = mgm::DecodeMotionRecord(numbers.data(), numbers.size());
          EXPECT_EQ(out.Parameters.Method, in.Parameters.Method);
          EXPECT_EQ(out.Parameters.Kernel.Type, in.Parameters.Kernel.Type);
          EXPECT_EQ(out.Parameters.Kernel.Shape, in.Parameters.Kernel.Shape);
          EXPECT_EQ(out.Parameters.AffineTerm, in.Parameters.AffineTerm);
          EXPECT_EQ(out.Parameters.Mode, in.Parameters.Mode);
          EXPECT_EQ(out.Parameters.Beta, in.Parameters.Beta);
          EXPECT_EQ(out.PreviousReference, in.PreviousReference);
        }
}

TEST(StageRecord, ABadRecordIsRefusedWithAMessage)
{
  const auto good = mgm::EncodeMotionRecord(mgm::MotionRecord());
  auto refused = [&](std::size_t field, double value, const char* said)
  {
    auto numbers = good;
    numbers[field] = value;
    try
    {
      mgm::DecodeMotionRecord(numbers.data(), numbers.size());
      ADD_FAILURE() << mgm::MotionRecordFields[field] << " = " << value << " was accepted";
    }
    catch (const mgm::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(said), std::string::npos) << e.what();
    }
  };
  refused(0, 0.0, "this MGM reads version 1");
  refused(1, 9.0, "Method is 9");
  refused(1, 1.5, "Method is 1.5");
  refused(2, -1.0, "Kernel is -1");
  refused(5, NAN, "ShapeMatchingMode is nan");
  refused(3, INFINITY, "ShapeParameter");
  refused(6, 2.0, "Beta is 2");
  EXPECT_THROW(mgm::DecodeMotionRecord(good.data(), 7), mgm::Error) << "the 7 numbers of before";
}
