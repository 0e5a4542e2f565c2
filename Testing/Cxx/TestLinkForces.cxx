// SPDX-License-Identifier: GPL-3.0-or-later
// The links' forces four at a time (AVX2 where the processor has it) against the same
// forces one link at a time: bit for bit, breaks, yields, broken and zero-length links
// and the tail of a block included; and against the spring and damping formula.
#include "MGMLinkForces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace
{
struct Links
{
  std::vector<mgm::HotLink> Hot;
  std::vector<double> X, V, Rest;
  std::vector<char> Intact;
};

/// Seeded: masses near a line, links of 1-3 spacings, every kind of link among them.
Links RandomLinks(unsigned seed, std::size_t masses, std::size_t links)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), unit(0.0, 1.0);
  Links n;
  for (std::size_t i = 0; i < masses; ++i)
  {
    n.X.insert(
      n.X.end(), { static_cast<double>(i) + jitter(random), jitter(random), jitter(random) });
    n.V.insert(n.V.end(), { jitter(random), jitter(random), jitter(random) });
  }
  for (std::size_t k = 0; k < links; ++k)
  {
    const auto a = static_cast<std::uint32_t>(random() % (masses - 3));
    const auto b = static_cast<std::uint32_t>(a + 1 + random() % 3);
    const double kind = unit(random);
    mgm::HotLink l{ a, b, 10.0 + 90.0 * unit(random), unit(random), 0.0, 0.0 };
    if (kind < 0.3)
    {
      l.BreakingElongation = 0.15; // some break
    }
    else if (kind < 0.6)
    {
      l.PlasticYield = 0.1; // some yield
    }
    n.Hot.push_back(l);
    n.Rest.push_back(kind > 0.95 ? 0.0 : (b - a) * (0.8 + 0.4 * unit(random)));
    n.Intact.push_back(kind > 0.9 && kind < 0.95 ? 0 : 1); // some broken before
  }
  // a link of length 0: two masses in one place
  const mgm::HotLink& zero = n.Hot[links / 2];
  std::copy_n(&n.X[3 * zero.A], 3, &n.X[3 * zero.B]);
  return n;
}
} // namespace

TEST(LinkForces, FourAtATimeGivesTheOneAtATimeBits)
{
  const unsigned seed = 20261220;
  std::printf("seed %u\n", seed);
  for (std::size_t count : { 1003, 4096, 7 })
  {
    for (bool check : { false, true })
    {
      Links one = RandomLinks(seed, 400, count), four = one;
      std::vector<char> brokeOne(count, 0), brokeFour(count, 0);
      std::vector<double> fOne(3 * count, -1.0), fFour(3 * count, -1.0);
      const bool anyOne = mgm::ComputeLinkForcesOneAtATime(one.Hot.data(),
        0,
        count,
        one.X.data(),
        one.V.data(),
        check,
        { one.Rest.data(), one.Intact.data(), brokeOne.data() },
        fOne.data());
      // in two ranges, as two threads call it: a block boundary off the multiples of 4
      bool anyFour = mgm::ComputeLinkForces(four.Hot.data(),
        0,
        count / 2 + 1,
        four.X.data(),
        four.V.data(),
        check,
        { four.Rest.data(), four.Intact.data(), brokeFour.data() },
        fFour.data());
      anyFour = mgm::ComputeLinkForces(four.Hot.data(),
                  count / 2 + 1,
                  count,
                  four.X.data(),
                  four.V.data(),
                  check,
                  { four.Rest.data(), four.Intact.data(), brokeFour.data() },
                  fFour.data()) ||
                anyFour;
      EXPECT_EQ(anyOne, anyFour);
      if (count > 7)
      {
        EXPECT_EQ(anyOne, check) << "a weak test: no link broke, or one broke unchecked";
      }
      EXPECT_EQ(0, std::memcmp(fOne.data(), fFour.data(), sizeof(double) * fOne.size()));
      EXPECT_EQ(0, std::memcmp(one.Rest.data(), four.Rest.data(), sizeof(double) * count));
      EXPECT_EQ(one.Intact, four.Intact);
      EXPECT_EQ(brokeOne, brokeFour);
      // the formula itself, for the links that act: k (l - r) + c (dv . u), along u
      for (std::size_t k = 0; k < count; ++k)
      {
        const mgm::HotLink& l = one.Hot[k];
        double d[3], dv[3], length = 0.0, closing = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          d[c] = one.X[3 * l.B + c] - one.X[3 * l.A + c];
          dv[c] = one.V[3 * l.B + c] - one.V[3 * l.A + c];
          length += d[c] * d[c];
        }
        length = std::sqrt(length);
        for (int c = 0; c < 3; ++c)
        {
          closing += length > 0 ? dv[c] * d[c] / length : 0.0;
        }
        const double magnitude = l.Stiffness * (length - one.Rest[k]) + l.Damping * closing;
        for (int c = 0; c < 3; ++c)
        {
          const double want = one.Intact[k] && length > 0 ? magnitude * d[c] / length : 0.0;
          EXPECT_NEAR(fOne[3 * k + c], want, 1e-12 * (1.0 + std::abs(want))) << "link " << k;
        }
      }
    }
  }
}
