// SPDX-License-Identifier: GPL-3.0-or-later
// The linear mappings' per-frame product four nodes at a time (AVX2 where the processor
// has it) against one node at a time: bit for bit, for widths 1 to 30, padded (-1) ids,
// the last particle, block tails and 1-3 threads; and against the sum written out here.
#include "MGMInterpolation.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace
{
struct Frame
{
  mgm::LinearMapping Mapping;
  std::vector<double> Nodes, Rest, Current;
};

/// Seeded: nodes, particles at rest and moved, and `width` (id, coefficient) per node,
/// about one in six ids -1 (padding); the last particle is used.
Frame RandomFrame(unsigned seed, std::size_t nodes, int width, std::int64_t particles)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Frame f;
  f.Mapping.Width = width;
  f.Mapping.NumberOfParticles = particles;
  for (std::size_t i = 0; i < nodes * width; ++i)
  {
    const bool padding = random() % 6 == 0;
    f.Mapping.Ids.push_back(padding ? -1 : static_cast<std::int64_t>(random() % particles));
    f.Mapping.Coefficients.push_back(padding ? 0.0 : unit(random));
  }
  if (nodes > 0)
  {
    f.Mapping.Ids.back() = particles - 1;
  }
  for (std::size_t i = 0; i < 3 * nodes; ++i)
  {
    f.Nodes.push_back(10.0 * unit(random));
  }
  for (std::int64_t i = 0; i < 3 * particles; ++i)
  {
    f.Rest.push_back(10.0 * unit(random));
    f.Current.push_back(f.Rest.back() + unit(random));
  }
  return f;
}

struct Moved
{
  std::vector<double> Points, Displacements;
};

Moved Apply(const Frame& f, bool oneAtATime, bool displacements)
{
  const std::size_t n = f.Nodes.size() / 3;
  Moved m{ std::vector<double>(3 * n, -7.0), std::vector<double>(3 * n, -7.0) };
  (oneAtATime ? mgm::ApplyLinearMappingOneAtATime : mgm::ApplyLinearMapping)(f.Mapping,
    f.Nodes.data(),
    n,
    f.Rest.data(),
    f.Current.data(),
    m.Points.data(),
    displacements ? m.Displacements.data() : nullptr);
  return m;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
} // namespace

TEST(ApplyMapping, FourAtATimeGivesTheOneAtATimeBits)
{
  const unsigned seed = 20261220;
  std::printf("seed %u\n", seed);
  unsigned s = seed;
  for (const std::size_t nodes :
    { 0, 1, 5, 7, 1003, 40001 }) // 40001: past the threshold of threads
  {
    for (const int width : { 1, 3, 4, 8, 30 })
    {
      const Frame f = RandomFrame(s++, nodes, width, width == 30 ? 30 : 1000);
      const Moved reference = Apply(f, true, true);
      for (const int threads : { 1, 2, 3 })
      {
        omp_set_num_threads(threads);
        const Moved fast = Apply(f, false, true);
        EXPECT_TRUE(SameBits(fast.Points, reference.Points))
          << nodes << " nodes, width " << width << ", " << threads << " threads";
        EXPECT_TRUE(SameBits(fast.Displacements, reference.Displacements))
          << nodes << " nodes, width " << width << ", " << threads << " threads";
      }
      // without displacements: the points alone, the other array untouched
      const Moved points = Apply(f, false, false);
      EXPECT_TRUE(SameBits(points.Points, reference.Points));
      EXPECT_TRUE(SameBits(points.Displacements, std::vector<double>(3 * nodes, -7.0)));
      // the sum of eq. 3-7 written out
      for (std::size_t v = 0; v < nodes; ++v)
      {
        for (int a = 0; a < 3; ++a)
        {
          double sum = 0.0;
          for (int k = 0; k < width; ++k)
          {
            const std::int64_t j = f.Mapping.Ids[v * width + k];
            if (j >= 0)
            {
              sum +=
                f.Mapping.Coefficients[v * width + k] * (f.Current[3 * j + a] - f.Rest[3 * j + a]);
            }
          }
          ASSERT_NEAR(reference.Points[3 * v + a], f.Nodes[3 * v + a] + sum, 1e-12);
          ASSERT_EQ(
            reference.Displacements[3 * v + a], reference.Points[3 * v + a] - f.Nodes[3 * v + a]);
        }
      }
    }
  }
  omp_set_num_threads(omp_get_num_procs());
}
