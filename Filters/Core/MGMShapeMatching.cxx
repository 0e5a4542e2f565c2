// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMShapeMatching.h"

#include "MGMError.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>

namespace mgm
{
namespace
{
using Vector9 = Eigen::Matrix<double, 9, 1>;
using Matrix9 = Eigen::Matrix<double, 9, 9>;
using Matrix39 = Eigen::Matrix<double, 3, 9>;

Vector9 Quadratic(const Eigen::Vector3d& q)
{
  Vector9 v;
  v << q[0], q[1], q[2], q[0] * q[0], q[1] * q[1], q[2] * q[2], q[0] * q[1], q[1] * q[2],
    q[2] * q[0];
  return v;
}

/// The rotation of the polar decomposition of a (reflection removed).
Eigen::Matrix3d Rotation(const Eigen::Matrix3d& a)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0)
  {
    u.col(2) = -u.col(2);
  }
  return u * v.transpose();
}

enum class Level
{
  Translation,
  Rigid,
  Linear,
  Quadratic,
};
} // namespace

struct ShapeMatching::Internals
{
  struct Cluster
  {
    std::vector<std::int64_t> Particles, Nodes;
    std::vector<double> Weights;
    std::vector<Eigen::Vector3d> Q; ///< rest particle offsets from the rest centroid
    Eigen::Vector3d RestCentroid = Eigen::Vector3d::Zero();
    Eigen::Matrix3d AqqInverse = Eigen::Matrix3d::Identity();
    Matrix9 QuadraticInverse = Matrix9::Identity();
    Level Use = Level::Translation;
  };
  std::vector<Cluster> Clusters;
  double Beta = 0.0;
  std::size_t Fallbacks = 0;
  std::string FallbackReason;
};

ShapeMatching::ShapeMatching(const Association& association,
  const std::int64_t* clusters,
  const double* restNodes,
  const double* restParticles,
  std::size_t numberOfParticles,
  const double* weights,
  ShapeMatchingMode mode,
  double beta)
  : Data(new Internals)
{
  if (!(beta >= 0.0 && beta <= 1.0))
  {
    throw Error("Beta is " + std::to_string(beta) +
                ": it blends the fit with the rotation and lies in [0, 1].");
  }
  Data->Beta = beta;
  std::map<std::int64_t, std::size_t> index;
  for (std::size_t node = 0; node < association.NumberOfNodes; ++node)
  {
    auto found = index.emplace(clusters[node], Data->Clusters.size());
    if (found.second)
    {
      Data->Clusters.emplace_back();
      for (int k = 0; k < association.Width; ++k)
      {
        const std::int64_t j = association.Ids[node * association.Width + k];
        if (j >= 0 && static_cast<std::size_t>(j) < numberOfParticles)
        {
          Data->Clusters.back().Particles.push_back(j);
        }
      }
    }
    Data->Clusters[found.first->second].Nodes.push_back(static_cast<std::int64_t>(node));
  }
  const Level wanted = mode == ShapeMatchingMode::Rigid    ? Level::Rigid
                       : mode == ShapeMatchingMode::Linear ? Level::Linear
                                                           : Level::Quadratic;
  for (Internals::Cluster& c : Data->Clusters)
  {
    if (c.Particles.empty())
    {
      continue; // static nodes
    }
    double total = 0.0;
    for (std::int64_t j : c.Particles)
    {
      const double w = weights ? weights[j] : 1.0;
      c.Weights.push_back(w);
      c.RestCentroid += w * Eigen::Vector3d(restParticles + 3 * j);
      total += w;
    }
    c.RestCentroid /= total;
    Eigen::Matrix3d aqq = Eigen::Matrix3d::Zero();
    Matrix9 quadratic = Matrix9::Zero();
    for (std::size_t i = 0; i < c.Particles.size(); ++i)
    {
      const Eigen::Vector3d q =
        Eigen::Vector3d(restParticles + 3 * c.Particles[i]) - c.RestCentroid;
      c.Q.push_back(q);
      aqq += c.Weights[i] * q * q.transpose();
      const Vector9 q9 = Quadratic(q);
      quadratic += c.Weights[i] * q9 * q9.transpose();
    }
    // The highest level the particles carry: rank 3 for a linear fit, 9 for a quadratic one,
    // rank >= 2 for a rotation (collinear particles leave the roll about their line free).
    Eigen::FullPivLU<Eigen::Matrix3d> lu3(aqq);
    lu3.setThreshold(1e-10);
    Eigen::FullPivLU<Matrix9> lu9(quadratic);
    lu9.setThreshold(1e-10);
    Level can = lu3.rank() >= 2 ? Level::Rigid : Level::Translation;
    if (lu3.rank() == 3)
    {
      can = Level::Linear;
      c.AqqInverse = aqq.inverse();
      if (lu9.rank() == 9)
      {
        can = Level::Quadratic;
        c.QuadraticInverse = quadratic.inverse();
      }
    }
    c.Use = std::min(wanted, can);
    if (c.Use < wanted && Data->Fallbacks++ == 0)
    {
      static const char* names[] = { "translation", "rigid", "linear", "quadratic" };
      Data->FallbackReason = "a cluster of " + std::to_string(c.Particles.size()) +
                             " particles cannot carry a " + names[static_cast<int>(wanted)] +
                             " match (too few, collinear or coplanar "
                             "at rest) and uses a " +
                             names[static_cast<int>(c.Use)] + " one";
    }
  }
}

ShapeMatching::~ShapeMatching() = default;

std::size_t ShapeMatching::Fallbacks() const
{
  return Data->Fallbacks;
}

const std::string& ShapeMatching::FallbackReason() const
{
  return Data->FallbackReason;
}

void ShapeMatching::Apply(const double* restNodes,
  const double* currentParticles,
  double* movedNodes,
  double* displacements) const
{
  const std::int64_t count = static_cast<std::int64_t>(Data->Clusters.size());
  const double beta = Data->Beta;
  const double* rest = restNodes;
#pragma omp parallel for schedule(dynamic, 16) if (count > 64)
  for (std::int64_t ci = 0; ci < count; ++ci)
  {
    const Internals::Cluster& c = Data->Clusters[ci];
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Matrix3d apq = Eigen::Matrix3d::Zero();
    Matrix39 apq9 = Matrix39::Zero();
    if (!c.Particles.empty())
    {
      double total = 0.0;
      for (std::size_t i = 0; i < c.Particles.size(); ++i)
      {
        centroid += c.Weights[i] * Eigen::Vector3d(currentParticles + 3 * c.Particles[i]);
        total += c.Weights[i];
      }
      centroid /= total;
      for (std::size_t i = 0; i < c.Particles.size(); ++i)
      {
        const Eigen::Vector3d p = Eigen::Vector3d(currentParticles + 3 * c.Particles[i]) - centroid;
        apq += c.Weights[i] * p * c.Q[i].transpose();
        if (c.Use == Level::Quadratic)
        {
          apq9 += c.Weights[i] * p * Quadratic(c.Q[i]).transpose();
        }
      }
    }
    Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
    Matrix39 t9 = Matrix39::Zero();
    if (c.Use >= Level::Rigid)
    {
      t = Rotation(apq);
    }
    if (c.Use == Level::Linear)
    {
      Eigen::Matrix3d a = apq * c.AqqInverse;
      const double det = a.determinant();
      if (det > 0)
      {
        a /= std::cbrt(det); // volume kept (Müller et al. 2005, 4.3)
      }
      t = beta * a + (1.0 - beta) * t;
    }
    if (c.Use == Level::Quadratic)
    {
      t9 = beta * (apq9 * c.QuadraticInverse);
      t9.leftCols<3>() += (1.0 - beta) * t;
    }
    for (std::int64_t node : c.Nodes)
    {
      const Eigen::Vector3d x0(rest + 3 * node);
      Eigen::Vector3d x = x0;
      if (!c.Particles.empty())
      {
        const Eigen::Vector3d q = x0 - c.RestCentroid;
        x = centroid + (c.Use == Level::Quadratic ? Eigen::Vector3d(t9 * Quadratic(q))
                                                  : Eigen::Vector3d(t * q));
      }
      for (int a = 0; a < 3; ++a)
      {
        movedNodes[3 * node + a] = x[a];
        if (displacements)
        {
          displacements[3 * node + a] = x[a] - x0[a];
        }
      }
    }
  }
}
} // namespace mgm
