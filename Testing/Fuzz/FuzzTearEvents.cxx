// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: mgm::fuzz::TearEvents (MGMFuzzTargets.h).
#include "MGMFuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mgm::fuzz::TearEvents(data, size);
  return 0;
}
