// SPDX-License-Identifier: GPL-3.0-or-later
// CSV motions: headers, ordering, and errors that name the line.
#include "MGMError.h"
#include "MGMMotionCSV.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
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

TEST(MotionCSV, RoundTripIsExact)
{
  std::mt19937_64 rng(20260);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  std::vector<mgm::MotionFrame> frames(5);
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    frames[f].Time = 0.1 * f + 1e-17 * f; // times and coordinates that need all 17 digits
    for (std::int64_t id : std::vector<std::int64_t>{ 0, 7, 1234567890123, 9007199254740993, INT64_MAX })
    {
      frames[f].Ids.push_back(id);
      for (int c = 0; c < 3; ++c)
        frames[f].Points.push_back(u(rng) / 3.0);
    }
  }
  std::stringstream text;
  mgm::WriteMotionCSV(text, frames);
  const auto back = mgm::ReadMotionCSV(text, "round.csv");
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    EXPECT_EQ(back[f].Time, frames[f].Time);
    EXPECT_EQ(back[f].Ids, frames[f].Ids);
    EXPECT_EQ(back[f].Points, frames[f].Points);
  }
}

// Hostile input (each case of the bad-input issue that reaches the parser).
TEST(MotionCSV, LineEndingsByteOrderMarkAndSeparators)
{
  const std::vector<std::string> texts = { "time,id,x,y,z\r0,1,1,2,3\r1,1,4,5,6\r",
    "\xEF\xBB\xBFtime,id,x,y,z\r\n0,1,1,2,3\r\n1,1,4,5,6\r\n",
    "time\tid\tx\ty\tz\n0\t1\t1\t2\t3\n1\t1\t4\t5\t6\n",
    "time;id;x;y;z\n0;1;1;2;3\n1;1;4;5;6" };
  for (const std::string& text : texts)
  {
    const auto frames = Read(text);
    ASSERT_EQ(frames.size(), 2u) << text;
    EXPECT_EQ(frames[1].Ids, (std::vector<std::int64_t>{ 1 }));
    EXPECT_EQ(frames[1].Points, (std::vector<double>{ 4, 5, 6 }));
  }
}

TEST(MotionCSV, IdsAbove2To53AreReadExactly)
{
  const auto frames = Read("0,9007199254740993,0,0,0\n0,9007199254740992,1,1,1\n");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].Ids, (std::vector<std::int64_t>{ 9007199254740992, 9007199254740993 }));
  EXPECT_NE(ErrorOf("0,9223372036854775808,0,0,0\n").find("not an integer"), std::string::npos);
}

TEST(MotionCSV, NonFiniteTimesNegativeIdsAndRepeatedColumnsAreRefused)
{
  for (const char* time : { "inf", "-inf", "nan" })
  {
    const std::string error = ErrorOf(std::string("0,1,0,0,0\n") + time + ",1,1,1,1\n");
    EXPECT_NE(error.find("motion.csv:2:"), std::string::npos) << error;
    EXPECT_NE(error.find("not finite"), std::string::npos) << error;
  }
  EXPECT_NE(ErrorOf("nan,1,0,0,0\n1,1,0,0,0\n").find("motion.csv:1:"), std::string::npos);
  const std::string negative = ErrorOf("0,-6,0,0,0\n");
  EXPECT_NE(negative.find("particle id -6 is negative"), std::string::npos) << negative;
  const std::string twice = ErrorOf("time,id,x,x,y,z\n0,1,0,0,0,0\n");
  EXPECT_NE(twice.find("columns 3 ('x') and 4 ('x') both name the x"), std::string::npos) << twice;
}

TEST(MotionCSV, MessagesQuoteAtMost80CharactersOfALine)
{
  const std::string field(10 * 1000 * 1000, '7');
  const std::string error = ErrorOf("0,1,0,0," + field + "x\n");
  EXPECT_LT(error.size(), 600u);
  EXPECT_NE(error.find("characters)"), std::string::npos) << error.substr(0, 300);
}
