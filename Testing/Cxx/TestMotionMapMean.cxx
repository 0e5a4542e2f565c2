// SPDX-License-Identifier: GPL-3.0-or-later
// Mean and translation displacement fields (paper 4.2.2, eq. 3) against the formula.
#include "MGMInterpolation.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>
#include <omp.h>

namespace
{
using mgm::test::RandomPoints;

struct Scene
{
  std::vector<double> Nodes, Rest, Current;
  std::vector<std::int64_t> Ids;
  int Width = 4;
};

Scene RandomScene(std::mt19937& rng, std::size_t nodes = 5000, std::size_t particles = 30)
{
  Scene s;
  s.Nodes = RandomPoints(nodes, rng);
  s.Rest = RandomPoints(particles, rng);
  s.Current = RandomPoints(particles, rng);
  std::uniform_int_distribution<std::int64_t> pick(-1, static_cast<std::int64_t>(particles) - 1);
  s.Ids.resize(nodes * s.Width);
  for (auto& id : s.Ids)
  {
    id = pick(rng);
  }
  return s;
}

enum class Method
{
  Translation,
  Mean,
};

std::vector<double> Map(const Scene& s, Method method)
{
  const mgm::Association association{ s.Ids.data(), s.Nodes.size() / 3, s.Width };
  const mgm::LinearMapping mapping = mgm::MeanMapping(association, method == Method::Translation);
  std::vector<double> moved(s.Nodes.size());
  mgm::ApplyLinearMapping(mapping,
    s.Nodes.data(),
    s.Nodes.size() / 3,
    s.Rest.data(),
    s.Current.data(),
    moved.data(),
    nullptr);
  return moved;
}
} // namespace

TEST(MotionMapMean, MeanIsTheMeanDisplacement)
{
  std::mt19937 rng(mgm::test::Seed(3));
  const Scene s = RandomScene(rng);
  const auto moved = Map(s, Method::Mean);
  for (std::size_t i = 0; i < s.Nodes.size() / 3; ++i)
  {
    double sum[3] = { 0, 0, 0 };
    int n = 0;
    for (int k = 0; k < s.Width; ++k)
    {
      const std::int64_t j = s.Ids[i * s.Width + k];
      if (j >= 0)
      {
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += s.Current[3 * j + c] - s.Rest[3 * j + c];
        }
        ++n;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_NEAR(moved[3 * i + c], s.Nodes[3 * i + c] + (n ? sum[c] / n : 0.0), 1e-14)
        << "node " << i;
    }
  }
}

TEST(MotionMapMean, TranslationFollowsTheFirstParticle)
{
  std::mt19937 rng(mgm::test::Seed(5));
  const Scene s = RandomScene(rng);
  const auto moved = Map(s, Method::Translation);
  for (std::size_t i = 0; i < s.Nodes.size() / 3; ++i)
  {
    std::int64_t j = -1; // the best particle: the first one present
    for (int k = 0; k < s.Width && j < 0; ++k)
      j = s.Ids[i * s.Width + k];
    for (int c = 0; c < 3; ++c)
    {
      const double d = j >= 0 ? s.Current[3 * j + c] - s.Rest[3 * j + c] : 0.0;
      ASSERT_EQ(moved[3 * i + c], s.Nodes[3 * i + c] + d) << "node " << i;
    }
  }
}

TEST(MotionMapMean, RigidTranslationMovesTheMeshRigidly)
{
  std::mt19937 rng(mgm::test::Seed(8));
  Scene s = RandomScene(rng);
  const double t[3] = { 0.25, -1.5, 3.0 };
  for (std::size_t j = 0; j < s.Rest.size(); ++j)
  {
    s.Current[j] = s.Rest[j] + t[j % 3];
  }
  for (auto method : { Method::Mean, Method::Translation })
  {
    const auto moved = Map(s, method);
    for (std::size_t i = 0; i < s.Nodes.size() / 3; ++i)
    {
      bool driven = false;
      for (int k = 0; k < s.Width; ++k)
      {
        driven = driven || s.Ids[i * s.Width + k] >= 0;
      }
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_NEAR(moved[3 * i + c] - s.Nodes[3 * i + c], driven ? t[c] : 0.0, 1e-12)
          << "node " << i;
      }
    }
  }
}

TEST(MotionMapMean, SameResultOnOneAndTwoThreads)
{
  std::mt19937 rng(mgm::test::Seed(13));
  const Scene s = RandomScene(rng, 100000, 50);
  omp_set_num_threads(1);
  const auto one = Map(s, Method::Mean);
  omp_set_num_threads(2);
  const auto two = Map(s, Method::Mean);
  EXPECT_EQ(one, two);
}
