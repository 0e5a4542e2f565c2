// SPDX-License-Identifier: GPL-3.0-or-later
// Seeded random inputs for the core tests; every test prints the seed it used.
#ifndef MGMTestUtilities_h
#define MGMTestUtilities_h

#include <cstdint>
#include <iostream>
#include <random>
#include <vector>

namespace mgm
{
namespace test
{
inline std::uint32_t Seed(std::uint32_t seed)
{
  std::cout << "[ seed     ] " << seed << std::endl;
  return seed;
}

inline std::vector<double> RandomPoints(std::size_t n,
  std::mt19937& rng,
  double low = -1.0,
  double high = 1.0)
{
  std::uniform_real_distribution<double> u(low, high);
  std::vector<double> points(3 * n);
  for (double& c : points)
  {
    c = u(rng);
  }
  return points;
}
} // namespace test
} // namespace mgm

#endif
