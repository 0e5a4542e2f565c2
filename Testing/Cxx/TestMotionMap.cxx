// SPDX-License-Identifier: GPL-3.0-or-later
// Motion mapping (paper 4.2): exactness on rigid and affine motions, interpolation,
// the weighted-mean formula, singular particle sets, thread counts.
#include "MGMError.h"
#include "MGMInterpolation.h"
#include "MGMFilter.h"
#include "MGMShapeMatching.h"
#include "MGMTestUtilities.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

namespace
{
using mgm::test::RandomPoints;

/// Nodes, particles, and an association of `width` nearest particles, one cluster per set.
struct Scene
{
  std::vector<double> Nodes, Particles;
  std::vector<std::int64_t> Ids, Clusters;
  int Width;
  mgm::Association Association() const { return { Ids.data(), Nodes.size() / 3, Width }; }
};

Scene MakeScene(std::mt19937& rng, std::size_t nodes, std::size_t particles, int width)
{
  Scene s;
  s.Nodes = RandomPoints(nodes, rng);
  s.Particles = RandomPoints(particles, rng, -1.2, 1.2);
  s.Width = width;
  s.Ids.resize(nodes * width);
  for (std::size_t i = 0; i < nodes; ++i)
  {
    std::vector<std::pair<double, std::int64_t>> d;
    for (std::size_t j = 0; j < particles; ++j)
    {
      double r = 0;
      for (int c = 0; c < 3; ++c)
        r += std::pow(s.Nodes[3 * i + c] - s.Particles[3 * j + c], 2);
      d.emplace_back(r, static_cast<std::int64_t>(j));
    }
    std::sort(d.begin(), d.end());
    for (int k = 0; k < width; ++k)
      s.Ids[i * width + k] = d[k].second;
  }
  s.Clusters.resize(nodes);
  mgm::LabelClusters(s.Ids.data(), nodes, width, s.Clusters.data());
  return s;
}

/// x -> M x + t for every point.
std::vector<double> Transform(const std::vector<double>& points,
  const double m[9],
  const double t[3])
{
  std::vector<double> out(points.size());
  for (std::size_t i = 0; i < points.size() / 3; ++i)
    for (int r = 0; r < 3; ++r)
      out[3 * i + r] = m[3 * r] * points[3 * i] + m[3 * r + 1] * points[3 * i + 1] +
                       m[3 * r + 2] * points[3 * i + 2] + t[r];
  return out;
}

void RandomRotation(std::mt19937& rng, double m[9])
{
  std::uniform_real_distribution<double> u(-1, 1);
  double q[4] = { u(rng), u(rng), u(rng), u(rng) };
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& x : q)
    x /= n;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r[9] = { 1 - 2 * (y * y + z * z),
    2 * (x * y - w * z),
    2 * (x * z + w * y),
    2 * (x * y + w * z),
    1 - 2 * (x * x + z * z),
    2 * (y * z - w * x),
    2 * (x * z - w * y),
    2 * (y * z + w * x),
    1 - 2 * (x * x + y * y) };
  std::copy(r, r + 9, m);
}

std::vector<double> MoveLinear(const Scene& s,
  const mgm::LinearMapping& m,
  const std::vector<double>& current)
{
  std::vector<double> moved(s.Nodes.size());
  mgm::ApplyLinearMapping(m,
    s.Nodes.data(),
    s.Nodes.size() / 3,
    s.Particles.data(),
    current.data(),
    moved.data(),
    nullptr);
  return moved;
}

std::vector<double> MoveShape(const Scene& s,
  mgm::ShapeMatchingMode mode,
  double beta,
  const std::vector<double>& current)
{
  mgm::ShapeMatching matching(s.Association(),
    s.Clusters.data(),
    s.Nodes.data(),
    s.Particles.data(),
    s.Particles.size() / 3,
    nullptr,
    mode,
    beta);
  std::vector<double> moved(s.Nodes.size());
  matching.Apply(s.Nodes.data(), current.data(), moved.data(), nullptr);
  return moved;
}

void ExpectNear(const std::vector<double>& a,
  const std::vector<double>& b,
  double tolerance,
  const char* what)
{
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  EXPECT_LE(worst, tolerance) << what;
}

const mgm::Kernel Gaussian{ mgm::KernelType::Gaussian, 1.5 };
const mgm::Kernel ThinPlate{ mgm::KernelType::ThinPlateSpline, 1.0 };
} // namespace

TEST(MotionMap, RigidMotionIsReproducedByEveryMethodThatCanRepresentIt)
{
  std::mt19937 rng(mgm::test::Seed(4201));
  const Scene s = MakeScene(rng, 3000, 60, 10);
  double r[9];
  RandomRotation(rng, r);
  const double t[3] = { 0.3, -1.2, 2.0 };
  const auto current = Transform(s.Particles, r, t);
  const auto expected = Transform(s.Nodes, r, t);
  ExpectNear(
    MoveLinear(
      s, mgm::BarycentricMapping(s.Association(), s.Nodes.data(), s.Particles.data()), current),
    expected,
    1e-9,
    "barycentric");
  for (const auto& kernel :
    { Gaussian, ThinPlate, mgm::Kernel{ mgm::KernelType::Multiquadric, 1.0 } })
    ExpectNear(
      MoveLinear(s,
        mgm::RBFMapping(
          s.Association(), s.Clusters.data(), s.Nodes.data(), s.Particles.data(), kernel, true),
        current),
      expected,
      1e-9,
      kernel.Name());
  for (auto mode : { mgm::ShapeMatchingMode::Rigid,
         mgm::ShapeMatchingMode::Linear,
         mgm::ShapeMatchingMode::Quadratic })
    for (double beta : { 0.0, 0.5, 1.0 })
      ExpectNear(MoveShape(s, mode, beta, current), expected, 1e-9, "shape matching");
  // the mean methods carry translations only
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const auto shifted = Transform(s.Particles, identity, t);
  const auto shiftedNodes = Transform(s.Nodes, identity, t);
  ExpectNear(
    MoveLinear(s,
      mgm::WeightedMeanMapping(s.Association(), s.Nodes.data(), s.Particles.data(), Gaussian),
      shifted),
    shiftedNodes,
    1e-12,
    "weighted mean");
  ExpectNear(
    MoveLinear(s, mgm::MeanMapping(s.Association(), false), shifted), shiftedNodes, 1e-12, "mean");
}

TEST(MotionMap, AffineMotionIsReproducedByBarycentricAndAffineRBF)
{
  std::mt19937 rng(mgm::test::Seed(4202));
  const Scene s = MakeScene(rng, 2000, 50, 8);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  double m[9];
  for (int i = 0; i < 9; ++i)
    m[i] = (i % 4 == 0 ? 1.0 : 0.0) + u(rng);
  const double t[3] = { u(rng), u(rng), u(rng) };
  const auto current = Transform(s.Particles, m, t);
  const auto expected = Transform(s.Nodes, m, t);
  ExpectNear(
    MoveLinear(
      s, mgm::BarycentricMapping(s.Association(), s.Nodes.data(), s.Particles.data()), current),
    expected,
    1e-9,
    "barycentric");
  ExpectNear(
    MoveLinear(s,
      mgm::RBFMapping(
        s.Association(), s.Clusters.data(), s.Nodes.data(), s.Particles.data(), Gaussian, true),
      current),
    expected,
    1e-9,
    "rbf with its affine term");
}

TEST(MotionMap, RBFInterpolatesTheParticles)
{
  std::mt19937 rng(mgm::test::Seed(4203));
  Scene s = MakeScene(rng, 500, 30, 6);
  // put node i at the rest position of its first particle
  for (std::size_t i = 0; i < 500; ++i)
    for (int c = 0; c < 3; ++c)
      s.Nodes[3 * i + c] = s.Particles[3 * s.Ids[i * s.Width] + c];
  const auto current = RandomPoints(30, rng);
  for (bool affine : { true, false })
  {
    const auto moved = MoveLinear(s,
      mgm::RBFMapping(
        s.Association(), s.Clusters.data(), s.Nodes.data(), s.Particles.data(), Gaussian, affine),
      current);
    for (std::size_t i = 0; i < 500; ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(moved[3 * i + c], current[3 * s.Ids[i * s.Width] + c], 1e-9) << "node " << i;
  }
}

TEST(MotionMap, WeightedMeanIsTheFormula)
{
  std::mt19937 rng(mgm::test::Seed(4204));
  const Scene s = MakeScene(rng, 1000, 20, 5);
  const auto current = RandomPoints(20, rng);
  const mgm::Kernel kernel{ mgm::KernelType::InverseQuadratic, 2.0 };
  const auto moved = MoveLinear(s,
    mgm::WeightedMeanMapping(s.Association(), s.Nodes.data(), s.Particles.data(), kernel),
    current);
  for (std::size_t i = 0; i < 1000; ++i)
  {
    double sum = 0, d[3] = { 0, 0, 0 };
    for (int k = 0; k < s.Width; ++k)
    {
      const std::int64_t j = s.Ids[i * s.Width + k];
      double r = 0;
      for (int c = 0; c < 3; ++c)
        r += std::pow(s.Particles[3 * j + c] - s.Nodes[3 * i + c], 2);
      const double phi = 1.0 / (1.0 + 4.0 * r); // 1 / (1 + (e r)^2), e = 2
      sum += phi;
      for (int c = 0; c < 3; ++c)
        d[c] += phi * (current[3 * j + c] - s.Particles[3 * j + c]);
    }
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(moved[3 * i + c], s.Nodes[3 * i + c] + d[c] / sum, 1e-13) << "node " << i;
  }
  EXPECT_THROW(
    mgm::WeightedMeanMapping(s.Association(), s.Nodes.data(), s.Particles.data(), ThinPlate),
    mgm::Error);
}

TEST(MotionMap, SingularParticleSetsFallBackAndSaySo)
{
  // four coplanar particles (z = 0), and a node above them
  const std::vector<double> particles{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 };
  const std::vector<double> nodes{ 0.3, 0.3, 0.5 };
  const std::vector<std::int64_t> ids{ 0, 1, 2, 3 }, clusters{ 0 };
  const mgm::Association a{ ids.data(), 1, 4 };
  const auto bary = mgm::BarycentricMapping(a, nodes.data(), particles.data());
  EXPECT_EQ(bary.Fallbacks, 1u);
  EXPECT_NE(bary.FallbackReason.find("coplanar"), std::string::npos) << bary.FallbackReason;
  const auto rbf =
    mgm::RBFMapping(a, clusters.data(), nodes.data(), particles.data(), Gaussian, true);
  EXPECT_EQ(rbf.Fallbacks, 1u) << "no affine term on coplanar particles";
  // coincident particles: the RBF system is singular with or without the affine term
  const std::vector<double> same{ 0, 0, 0, 0, 0, 0, 1, 0, 0 };
  const std::vector<std::int64_t> three{ 0, 1, 2 };
  const mgm::Association b{ three.data(), 1, 3 };
  const auto singular =
    mgm::RBFMapping(b, clusters.data(), nodes.data(), same.data(), Gaussian, true);
  EXPECT_NE(singular.FallbackReason.find("singular"), std::string::npos) << singular.FallbackReason;
  EXPECT_DOUBLE_EQ(singular.Coefficients[0], 1.0 / 3.0) << "the mean";
  mgm::ShapeMatching line(
    b, clusters.data(), nodes.data(), same.data(), 3, nullptr, mgm::ShapeMatchingMode::Linear, 0.5);
  EXPECT_EQ(line.Fallbacks(), 1u);
  EXPECT_NE(line.FallbackReason().find("uses a translation"), std::string::npos)
    << line.FallbackReason();
}

TEST(MotionMap, SameResultOnOneAndTwoThreads)
{
  std::mt19937 rng(mgm::test::Seed(4205));
  const Scene s = MakeScene(rng, 60000, 200, 4);
  const auto current = RandomPoints(200, rng);
  const auto mapping =
    mgm::WeightedMeanMapping(s.Association(), s.Nodes.data(), s.Particles.data(), Gaussian);
  omp_set_num_threads(1);
  const auto one = MoveLinear(s, mapping, current);
  const auto shapeOne = MoveShape(s, mgm::ShapeMatchingMode::Linear, 0.3, current);
  omp_set_num_threads(2);
  EXPECT_EQ(one, MoveLinear(s, mapping, current));
  EXPECT_EQ(shapeOne, MoveShape(s, mgm::ShapeMatchingMode::Linear, 0.3, current));
}
