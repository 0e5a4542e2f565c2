// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMInterpolation.h"

#include "MGMGeometry.h"

#include "MGMError.h"
#include "MGMFilter.h" // PickNonPlanar

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>

namespace mgm
{
namespace
{

LinearMapping Empty(const Association& a)
{
  LinearMapping m;
  m.Width = a.Width;
  m.Ids.assign(a.NumberOfNodes * a.Width, -1);
  m.Coefficients.assign(a.NumberOfNodes * a.Width, 0.0);
  return m;
}

/// The node's particles, in the association's order.
std::vector<std::int64_t> ParticlesOf(const Association& a, std::size_t node)
{
  std::vector<std::int64_t> ids;
  for (int k = 0; k < a.Width; ++k)
  {
    const std::int64_t j = a.Ids[node * a.Width + k];
    if (j >= 0)
    {
      ids.push_back(j);
    }
  }
  return ids;
}

void SetMean(LinearMapping& m, std::size_t node, const std::vector<std::int64_t>& ids)
{
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    m.Ids[node * m.Width + k] = ids[k];
    m.Coefficients[node * m.Width + k] = 1.0 / static_cast<double>(ids.size());
  }
}

/// The mapping is complete: note how many particles it reads.
LinearMapping Finished(LinearMapping m)
{
  for (std::int64_t j : m.Ids)
  {
    m.NumberOfParticles = std::max(m.NumberOfParticles, j + 1);
  }
  return m;
}

void NoteFallback(LinearMapping& m, const std::string& reason)
{
  if (m.Fallbacks++ == 0)
  {
    m.FallbackReason = reason;
  }
}
} // namespace

double Kernel::operator()(double r) const
{
  const double s = (this->Shape * r) * (this->Shape * r);
  switch (this->Type)
  {
    case KernelType::Gaussian:
      return std::exp(-s);
    case KernelType::ShiftedLog:
      return std::log1p(s);
    case KernelType::Multiquadric:
      return std::sqrt(1.0 + s);
    case KernelType::InverseQuadratic:
      return 1.0 / (1.0 + s);
    case KernelType::InverseMultiquadric:
      return 1.0 / std::sqrt(1.0 + s);
    case KernelType::ThinPlateSpline:
      return r > 0.0 ? r * r * std::log(r) : 0.0;
    case KernelType::Custom:
      return this->Function(r);
  }
  return 0.0;
}

bool Kernel::Decreasing() const
{
  return this->Type == KernelType::Gaussian || this->Type == KernelType::InverseQuadratic ||
         this->Type == KernelType::InverseMultiquadric ||
         (this->Type == KernelType::Custom && this->CustomDecreasing);
}

const char* Kernel::Name() const
{
  if (this->Type == KernelType::Custom)
  {
    return this->CustomName.empty() ? "custom" : this->CustomName.c_str();
  }
  static const char* names[] = { "gaussian",
    "shifted log",
    "multiquadric",
    "inverse quadratic",
    "inverse multiquadric",
    "thin-plate spline" };
  return names[static_cast<int>(this->Type)];
}

LinearMapping MeanMapping(const Association& association, bool firstOnly)
{
  LinearMapping m = Empty(association);
  for (std::size_t node = 0; node < association.NumberOfNodes; ++node)
  {
    std::vector<std::int64_t> ids = ParticlesOf(association, node);
    if (firstOnly && ids.size() > 1)
    {
      ids.resize(1);
    }
    SetMean(m, node, ids);
  }
  return Finished(std::move(m));
}

LinearMapping WeightedMeanMapping(const Association& association,
  const double* nodes,
  const double* particles,
  const Kernel& kernel)
{
  if (!kernel.Decreasing())
  {
    throw Error(
      std::string("the ") + kernel.Name() +
      " kernel increases with distance: the weighted mean (eq. 4) needs a decreasing kernel "
      "(gaussian, inverse quadratic, inverse multiquadric).");
  }
  LinearMapping m = Empty(association);
  for (std::size_t node = 0; node < association.NumberOfNodes; ++node)
  {
    const std::vector<std::int64_t> ids = ParticlesOf(association, node);
    double sum = 0.0;
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      const double w = kernel(Distance(nodes + 3 * node, particles + 3 * ids[k]));
      m.Ids[node * m.Width + k] = ids[k];
      m.Coefficients[node * m.Width + k] = w;
      sum += w;
    }
    if (!(sum > 0.0) || !std::isfinite(sum))
    {
      NoteFallback(m,
        "node " + std::to_string(node) +
          ": every kernel weight vanishes (the particles are far "
          "for the shape parameter); lower the shape parameter");
      SetMean(m, node, ids);
      continue;
    }
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      m.Coefficients[node * m.Width + k] /= sum;
    }
  }
  return Finished(std::move(m));
}

LinearMapping BarycentricMapping(const Association& association,
  const double* nodes,
  const double* particles)
{
  LinearMapping m = Empty(association);
  for (std::size_t node = 0; node < association.NumberOfNodes; ++node)
  {
    const std::vector<std::int64_t> ids = ParticlesOf(association, node);
    std::int64_t picked[4];
    if (PickNonPlanar(particles, ids, picked) < 4)
    {
      NoteFallback(m,
        "node " + std::to_string(node) +
          ": its particles are coplanar or coincident at rest, so "
          "they span no tetrahedron; choose MGM Filter's Non Planar mode");
      SetMean(m, node, ids);
      continue;
    }
    Eigen::Matrix3d edges;
    const Eigen::Vector3d p0(particles + 3 * picked[0]);
    for (int c = 0; c < 3; ++c)
    {
      edges.col(c) = Eigen::Vector3d(particles + 3 * picked[c + 1]) - p0;
    }
    const Eigen::Vector3d l = edges.fullPivLu().solve(Eigen::Vector3d(nodes + 3 * node) - p0);
    const double lambda[4] = { 1.0 - l.sum(), l[0], l[1], l[2] };
    for (int k = 0; k < 4; ++k)
    {
      m.Ids[node * m.Width + k] = picked[k];
      m.Coefficients[node * m.Width + k] = lambda[k];
    }
  }
  return Finished(std::move(m));
}

namespace
{
/// The affine terms [1, (x - centre) / extent] of a set of particles (RBFMapping).
struct Frame
{
  double Centre[3] = { 0, 0, 0 };
  double Extent = 1.0;
  double Term(const double* x, int c) const
  {
    return c == 0 ? 1.0 : (x[c - 1] - this->Centre[c - 1]) / this->Extent;
  }
};

Frame FrameOf(const double* particles, const std::vector<std::int64_t>& ids)
{
  Frame frame;
  for (std::int64_t id : ids)
  {
    for (int k = 0; k < 3; ++k)
    {
      frame.Centre[k] += particles[3 * id + k] / static_cast<double>(ids.size());
    }
  }
  double extent = 0.0;
  for (std::int64_t id : ids)
  {
    extent = std::max(extent, Distance(particles + 3 * id, frame.Centre));
  }
  frame.Extent = extent > 0.0 ? extent : 1.0;
  return frame;
}
} // namespace

LinearMapping RBFMapping(const Association& association,
  const std::int64_t* clusters,
  const double* nodes,
  const double* particles,
  const Kernel& kernel,
  bool affineTerm)
{
  LinearMapping m = Empty(association);
  std::map<std::int64_t, std::vector<std::size_t>> members;
  for (std::size_t node = 0; node < association.NumberOfNodes; ++node)
  {
    members[clusters[node]].push_back(node);
  }
  for (const auto& cluster : members)
  {
    const std::vector<std::int64_t> ids = ParticlesOf(association, cluster.second.front());
    const int n = static_cast<int>(ids.size());
    if (n == 0)
    {
      continue;
    }
    // [Phi P; P^T 0] (symmetric), factorised once. P is [1 x y z] with the affine term;
    // when the particles cannot carry it (coplanar, collinear), [1] alone (translations
    // are still exact), then nothing. Scaled, so that a mesh of any size solves alike: P
    // in coordinates about the particles' centroid in units of their extent, Phi divided
    // by its largest entry (the same interpolant: the same polynomial space, a kernel
    // times a constant)
    const Frame frame = FrameOf(particles, ids);
    double largest = 0.0;
    for (int a = 0; a < n; ++a)
    {
      for (int b = 0; b < n; ++b)
      {
        largest = std::max(
          largest, std::abs(kernel(Distance(particles + 3 * ids[a], particles + 3 * ids[b]))));
      }
    }
    const double unit = largest > 0.0 && std::isfinite(largest) ? 1.0 / largest : 1.0;
    Eigen::FullPivLU<Eigen::MatrixXd> lu;
    int size = 0, terms = 0;
    for (int polynomial : { 4, 1, 0 })
    {
      if (!affineTerm && polynomial > 0)
      {
        continue;
      }
      size = n + polynomial;
      Eigen::MatrixXd system = Eigen::MatrixXd::Zero(size, size);
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          system(a, b) = unit * kernel(Distance(particles + 3 * ids[a], particles + 3 * ids[b]));
        }
        for (int c = 0; c < polynomial; ++c)
        {
          system(a, n + c) = system(n + c, a) = frame.Term(particles + 3 * ids[a], c);
        }
      }
      lu.compute(system);
      if (lu.isInvertible())
      {
        terms = polynomial;
        break;
      }
      size = 0;
    }
    if (size == 0)
    {
      NoteFallback(m,
        "cluster " + std::to_string(cluster.first) +
          ": its RBF system is singular (coincident "
          "particles, or too few for the " +
          kernel.Name() + " kernel)");
      for (std::size_t node : cluster.second)
      {
        SetMean(m, node, ids);
      }
      continue;
    }
    if (affineTerm && terms < 4)
    {
      NoteFallback(m,
        "cluster " + std::to_string(cluster.first) +
          ": fewer than 4 non-coplanar particles, so "
          "the affine term is reduced to a constant");
    }
    Eigen::VectorXd row(size);
    for (std::size_t node : cluster.second)
    {
      const double* x = nodes + 3 * node;
      for (int a = 0; a < n; ++a)
      {
        row[a] = unit * kernel(Distance(x, particles + 3 * ids[a]));
      }
      for (int c = 0; c < terms; ++c)
      {
        row[n + c] = frame.Term(x, c);
      }
      const Eigen::VectorXd c = lu.solve(row); // the system is symmetric: row . A^-1 = (A^-1 row)^T
      for (int a = 0; a < n; ++a)
      {
        m.Ids[node * m.Width + a] = ids[a];
        m.Coefficients[node * m.Width + a] = c[a];
      }
    }
  }
  return Finished(std::move(m));
}

} // namespace mgm
