// SPDX-License-Identifier: GPL-3.0-or-later
// Every committed fuzz input (the seed corpus and each input that once crashed, kept as a
// regression) through the same functions as the libFuzzer targets, in the ordinary build.
#include "MGMFuzzTargets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace
{
void RunCorpus(const char* target, void (*run)(const std::uint8_t*, std::size_t))
{
  const std::filesystem::path folder = std::filesystem::path(MGM_FUZZ_CORPUS) / target;
  std::size_t inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
  {
    std::ifstream file(entry.path(), std::ios::binary);
    const std::string bytes(
      (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    ++inputs;
  }
  EXPECT_GT(inputs, 0u) << "no corpus in " << folder;
}
} // namespace

TEST(FuzzCorpus, MotionCSV)
{
  RunCorpus("MotionCSV", mgm::fuzz::MotionCSV);
}

TEST(FuzzCorpus, MassNetwork)
{
  RunCorpus("MassNetwork", mgm::fuzz::MassNetwork);
}

TEST(FuzzCorpus, Validation)
{
  RunCorpus("Validation", mgm::fuzz::Validation);
}

TEST(FuzzCorpus, TearEvents)
{
  RunCorpus("TearEvents", mgm::fuzz::TearEvents);
}
