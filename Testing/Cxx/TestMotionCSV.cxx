// SPDX-License-Identifier: GPL-3.0-or-later
// CSV motions: headers, ordering, and errors that name the line.
#include "MGMError.h"
#include "MGMMotionCSV.h"

#include <gtest/gtest.h>

#include <sstream>

namespace
{
std::vector<mgm::MotionFrame> Read(const std::string& text)
{
  std::istringstream in(text);
  return mgm::ReadMotionCSV(in, "motion.csv");
}

std::string ErrorOf(const std::string& text)
{
  try
  {
    Read(text);
  }
  catch (const mgm::Error& e)
  {
    return e.what();
  }
  return "(no error)";
}
} // namespace

TEST(MotionCSV, WithoutHeaderRowsInAnyOrder)
{
  const auto frames = Read("1,7,1,1,1\n0,7,0,0,0\n0,2,5,6,7\n# comment\n\n1,2,5.5,6,7\n");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].Time, 0.0);
  EXPECT_EQ(frames[0].Ids, (std::vector<std::int64_t>{ 2, 7 }));
  EXPECT_EQ(frames[0].Points, (std::vector<double>{ 5, 6, 7, 0, 0, 0 }));
  EXPECT_EQ(frames[1].Points, (std::vector<double>{ 5.5, 6, 7, 1, 1, 1 }));
}

TEST(MotionCSV, HeaderNamesColumnsInAnyOrder)
{
  const auto frames = Read("X, y, Z, Frame, ParticleId, extra\n1,2,3,4,5,hello\n");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].Time, 4.0);
  EXPECT_EQ(frames[0].Ids, (std::vector<std::int64_t>{ 5 }));
  EXPECT_EQ(frames[0].Points, (std::vector<double>{ 1, 2, 3 }));
}

TEST(MotionCSV, MalformedLineIsNamed)
{
  const std::string e = ErrorOf("time,id,x,y,z\n0,0,1,2,3\n# c\n0,1,1,oops,3\n");
  EXPECT_NE(e.find("motion.csv:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("'oops'"), std::string::npos) << e;
  EXPECT_NE(e.find("y field"), std::string::npos) << e;
}

TEST(MotionCSV, MissingFieldIsNamed)
{
  const std::string e = ErrorOf("0,0,1,2,3\n0,1,1,2\n");
  EXPECT_NE(e.find("motion.csv:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("no z"), std::string::npos) << e;
}

TEST(MotionCSV, HeaderWithoutAColumn)
{
  const std::string e = ErrorOf("time,id,x,y\n0,0,1,2\n");
  EXPECT_NE(e.find("motion.csv:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("no z column"), std::string::npos) << e;
}

TEST(MotionCSV, DuplicateIdInAFrame)
{
  const std::string e = ErrorOf("0,3,1,2,3\n1,3,1,2,3\n0,3,4,5,6\n");
  EXPECT_NE(e.find("motion.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("first on line 1"), std::string::npos) << e;
}

TEST(MotionCSV, NonIntegerIdAndEmptyFile)
{
  EXPECT_NE(ErrorOf("0,1.5,1,2,3\n").find("not an integer"), std::string::npos);
  EXPECT_NE(ErrorOf("# nothing\n").find("no particle rows"), std::string::npos);
}
