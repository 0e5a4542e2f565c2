// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMSkin.h"

#include "MGMError.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace mgm
{
void SkinBinding::Add(SkinKind kind,
  std::int64_t cell,
  const std::int64_t* points,
  const double* weights,
  std::size_t n,
  const double offset[3])
{
  this->Kind.push_back(kind);
  this->Cell.push_back(cell);
  this->Points.insert(this->Points.end(), points, points + n);
  this->Weights.insert(this->Weights.end(), weights, weights + n);
  this->Offsets.push_back(static_cast<std::int64_t>(this->Points.size()));
  this->Offset.insert(this->Offset.end(), offset, offset + 3);
}

namespace
{
inline void Cross(const double* u, const double* v, double r[3])
{
  r[0] = u[1] * v[2] - u[2] * v[1];
  r[1] = u[2] * v[0] - u[0] * v[2];
  r[2] = u[0] * v[1] - u[1] * v[0];
}
inline double Dot(const double* u, const double* v)
{
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

/// x's barycentric coordinates in (a, b, c, d) by Cramer's rule (the inverse's rows are the
/// edges' cross products over the determinant), refusing a flat tetrahedron; with
/// `floor` > -inf, it stops at the first coordinate below it (x outside: false).
bool Barycentric(const double* a,
  const double* b,
  const double* c,
  const double* d,
  const double* x,
  double floor,
  double w[4])
{
  const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double e3[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  const double p[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
  double row[3];
  Cross(e2, e3, row);
  const double determinant = Dot(e1, row);
  double scale = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    scale = std::max({ scale, std::fabs(e1[k]), std::fabs(e2[k]), std::fabs(e3[k]) });
  }
  if (!(scale > 0.0) || !(std::fabs(determinant) > 1e-12 * scale * scale * scale))
  {
    return false; // flat
  }
  const double inverse = 1.0 / determinant;
  w[1] = Dot(p, row) * inverse;
  if (w[1] < floor)
  {
    return false;
  }
  Cross(e3, e1, row);
  w[2] = Dot(p, row) * inverse;
  if (w[2] < floor)
  {
    return false;
  }
  Cross(e1, e2, row);
  w[3] = Dot(p, row) * inverse;
  w[0] = 1.0 - w[1] - w[2] - w[3];
  return !(w[3] < floor) && !(w[0] < floor);
}
} // namespace

bool BarycentricWeights(const double* a,
  const double* b,
  const double* c,
  const double* d,
  const double* x,
  double w[4])
{
  return Barycentric(a, b, c, d, x, -std::numeric_limits<double>::infinity(), w);
}

void SkinBinding::AddMean(const std::vector<std::int64_t>& vertices)
{
  const double share = 1.0 / static_cast<double>(vertices.size());
  double offset[3] = { 0.0, 0.0, 0.0 };
  for (std::int64_t v : vertices)
  {
    for (std::int64_t i = this->Offsets[v]; i < this->Offsets[v + 1]; ++i)
    {
      this->Points.push_back(this->Points[i]);
      this->Weights.push_back(share * this->Weights[i]);
    }
    for (int k = 0; k < 3; ++k)
    {
      offset[k] += share * this->Offset[3 * v + k];
    }
  }
  this->Kind.push_back(SkinKind::Inside);
  this->Cell.push_back(this->Cell[vertices.front()]);
  this->Offsets.push_back(static_cast<std::int64_t>(this->Points.size()));
  this->Offset.insert(this->Offset.end(), offset, offset + 3);
}

void LocateInTetrahedra(const std::int64_t* cellOffsets,
  const std::int64_t* cellPoints,
  std::size_t numberOfCells,
  const double* points,
  std::size_t numberOfPoints,
  const double* queries,
  const std::int64_t* near,
  std::size_t numberOfQueries,
  std::int64_t* cells,
  double* weights,
  const std::function<void(double)>& progress)
{
  // the cells of each point (CSR), counted then filled in cell order
  std::vector<std::int64_t> starts(numberOfPoints + 1, 0), star(4 * numberOfCells);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (std::int64_t k = cellOffsets[c]; k < cellOffsets[c + 1]; ++k)
    {
      ++starts[cellPoints[k] + 1];
    }
  }
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    starts[p + 1] += starts[p];
  }
  star.resize(static_cast<std::size_t>(starts.back()));
  std::vector<std::int64_t> fill(starts.begin(), starts.end() - 1);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (std::int64_t k = cellOffsets[c]; k < cellOffsets[c + 1]; ++k)
    {
      star[fill[cellPoints[k]]++] = static_cast<std::int64_t>(c);
    }
  }
  const auto n = static_cast<std::int64_t>(numberOfQueries);
  const std::int64_t block =
    progress ? std::max<std::int64_t>(1, (n + 9) / 10) : std::max<std::int64_t>(n, 1);
  for (std::int64_t first = 0; first < n; first += block)
  {
    const std::int64_t last = std::min(n, first + block);
#pragma omp parallel for schedule(dynamic, 4096) if (last - first > ParallelThreshold)
    for (std::int64_t q = first; q < last; ++q)
    {
      const double* x = queries + 3 * q;
      cells[q] = -1;
      // a tetrahedron holds x when no barycentric weight is below -tolerance (the first in
      // star order: the same for any number of threads)
      auto holds = [&](std::int64_t c)
      {
        const std::int64_t* v = cellPoints + cellOffsets[c];
        double w[4];
        if (!Barycentric(points + 3 * v[0],
              points + 3 * v[1],
              points + 3 * v[2],
              points + 3 * v[3],
              x,
              -1e-12,
              w))
        {
          return false;
        }
        cells[q] = c;
        std::copy(w, w + 4, weights + 4 * q);
        return true;
      };
      const std::int64_t p = near[q];
      if (p < 0)
      {
        continue;
      }
      bool found = false;
      for (std::int64_t k = starts[p]; k < starts[p + 1] && !found; ++k)
      {
        found = holds(star[k]);
      }
      for (std::int64_t k = starts[p]; k < starts[p + 1] && !found; ++k)
      {
        const std::int64_t* v = cellPoints + cellOffsets[star[k]];
        for (int i = 0; i < 4 && !found; ++i)
        {
          for (std::int64_t m = starts[v[i]]; m < starts[v[i] + 1] && !found; ++m)
          {
            found = holds(star[m]);
          }
        }
      }
    }
    if (progress)
    {
      progress(static_cast<double>(last) / static_cast<double>(n));
    }
  }
}

void IndexCellsOfVertices(const std::vector<std::int64_t>& cellOfVertex,
  std::size_t first,
  std::vector<std::int64_t>& cells,
  std::vector<std::int64_t>& indexOfVertex)
{
  indexOfVertex.resize(cellOfVertex.size(), -1);
  std::unordered_map<std::int64_t, std::int64_t> indexOfCell;
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    indexOfCell.emplace(cells[k], static_cast<std::int64_t>(k));
  }
  for (std::size_t v = first; v < cellOfVertex.size(); ++v)
  {
    const std::int64_t c = cellOfVertex[v];
    if (c < 0)
    {
      indexOfVertex[v] = -1; // static
      continue;
    }
    const auto found = indexOfCell.emplace(c, static_cast<std::int64_t>(cells.size()));
    if (found.second)
    {
      cells.push_back(c);
    }
    indexOfVertex[v] = found.first->second;
  }
}

namespace
{
/// The mean of the `count` points `ids` of `points` (x, y, z each).
Eigen::Vector3d MeanOf(const double* points, const std::int64_t* ids, std::int64_t count)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::int64_t i = 0; i < count; ++i)
  {
    mean += Eigen::Map<const Eigen::Vector3d>(points + 3 * ids[i]);
  }
  return mean / static_cast<double>(count);
}
} // namespace

std::vector<double> CellRestFrames(const std::int64_t* cellOffsets,
  const std::int64_t* cellPoints,
  const std::vector<std::int64_t>& cells,
  const double* restPoints)
{
  std::vector<double> frames(RestFrameSize * cells.size(), 0.0);
  const auto n = static_cast<std::int64_t>(cells.size());
#pragma omp parallel for schedule(static) if (n > ParallelThreshold)
  for (std::int64_t k = 0; k < n; ++k)
  {
    const std::int64_t c = cells[k];
    const std::int64_t* first = cellPoints + cellOffsets[c];
    const std::int64_t count = cellOffsets[c + 1] - cellOffsets[c];
    const Eigen::Vector3d mean = MeanOf(restPoints, first, count);
    Eigen::Matrix3d rr = Eigen::Matrix3d::Zero();
    for (std::int64_t i = 0; i < count; ++i)
    {
      const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(restPoints + 3 * first[i]) - mean;
      rr += r * r.transpose();
    }
    double* frame = &frames[RestFrameSize * k];
    for (int i = 0; i < 3; ++i)
    {
      frame[i] = mean[i];
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(rr);
    if (count >= 4 && lu.isInvertible())
    {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(frame + 3) = lu.inverse();
      frame[12] = 1.0;
    }
  }
  return frames;
}

void CellDeformations(const std::int64_t* cellOffsets,
  const std::int64_t* cellPoints,
  const std::vector<std::int64_t>& cells,
  const double* restPoints,
  const std::vector<double>& restFrames,
  const double* movedPoints,
  std::vector<double>& gradients)
{
  gradients.resize(18 * cells.size()); // F per cell, then its cofactor per cell
  const auto n = static_cast<std::int64_t>(cells.size());
#pragma omp parallel for schedule(static) if (n > ParallelThreshold)
  for (std::int64_t k = 0; k < n; ++k)
  {
    const std::int64_t c = cells[k];
    const std::int64_t* first = cellPoints + cellOffsets[c];
    const std::int64_t count = cellOffsets[c + 1] - cellOffsets[c];
    const double* frame = &restFrames[RestFrameSize * k];
    double* g = &gradients[9 * k];
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> f(g);
    if (frame[12] == 0.0)
    {
      f.setIdentity(); // (degenerate at rest)
    }
    else
    {
      const Eigen::Vector3d movedMean = MeanOf(movedPoints, first, count);
      // F = (sum d r^T)(sum r r^T)^-1, r and d the points about their means
      const Eigen::Map<const Eigen::Vector3d> restMean(frame);
      Eigen::Matrix3d dr = Eigen::Matrix3d::Zero();
      for (std::int64_t i = 0; i < count; ++i)
      {
        const Eigen::Vector3d r =
          Eigen::Map<const Eigen::Vector3d>(restPoints + 3 * first[i]) - restMean;
        const Eigen::Vector3d d =
          Eigen::Map<const Eigen::Vector3d>(movedPoints + 3 * first[i]) - movedMean;
        dr += d * r.transpose();
      }
      f = dr * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(frame + 3);
    }
    // the normals' map: the cofactor of F (F^-T up to its determinant's size), its sign
    // that of the determinant so that a reflection keeps normals outward
    double* q = &gradients[9 * cells.size() + 9 * k];
    q[0] = g[4] * g[8] - g[5] * g[7];
    q[1] = g[5] * g[6] - g[3] * g[8];
    q[2] = g[3] * g[7] - g[4] * g[6];
    q[3] = g[2] * g[7] - g[1] * g[8];
    q[4] = g[0] * g[8] - g[2] * g[6];
    q[5] = g[1] * g[6] - g[0] * g[7];
    q[6] = g[1] * g[5] - g[2] * g[4];
    q[7] = g[2] * g[3] - g[0] * g[5];
    q[8] = g[0] * g[4] - g[1] * g[3];
    if (g[0] * q[0] + g[1] * q[1] + g[2] * q[2] < 0.0)
    {
      for (int i = 0; i < 9; ++i)
      {
        q[i] = -q[i];
      }
    }
  }
}

void EvaluateSkin(const SkinBinding& binding,
  const double* movedPoints,
  const double* restSkin,
  const std::vector<double>& gradients,
  const std::vector<std::int64_t>& gradientOfVertex,
  double* skin,
  const double* restNormals,
  double* normals)
{
  const auto n = static_cast<std::int64_t>(binding.Size());
#pragma omp parallel for schedule(static) if (n > ParallelThreshold)
  for (std::int64_t v = 0; v < n; ++v)
  {
    const std::int64_t begin = binding.Offsets[v], end = binding.Offsets[v + 1];
    double x[3] = { 0.0, 0.0, 0.0 };
    if (begin == end)
    {
      for (int k = 0; k < 3; ++k)
      {
        x[k] = restSkin[3 * v + k]; // static
      }
    }
    for (std::int64_t i = begin; i < end; ++i)
    {
      const double* p = movedPoints + 3 * binding.Points[i];
      for (int k = 0; k < 3; ++k)
      {
        x[k] += binding.Weights[i] * p[k];
      }
    }
    const std::int64_t g = gradientOfVertex[v];
    const double* f = g >= 0 ? &gradients[9 * g] : nullptr;
    const double* offset = &binding.Offset[3 * v];
    if (f && binding.Kind[v] != SkinKind::Inside)
    {
      for (int r = 0; r < 3; ++r)
      {
        x[r] += f[3 * r] * offset[0] + f[3 * r + 1] * offset[1] + f[3 * r + 2] * offset[2];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      skin[3 * v + k] = x[k];
    }
    if (!restNormals)
    {
      continue;
    }
    // a normal maps through the cofactor of F (computed once per cell)
    const double* m = restNormals + 3 * v;
    double out[3] = { m[0], m[1], m[2] };
    if (f)
    {
      const double* c = &gradients[9 * (gradients.size() / 18) + 9 * g];
      for (int r = 0; r < 3; ++r)
      {
        out[r] = c[3 * r] * m[0] + c[3 * r + 1] * m[1] + c[3 * r + 2] * m[2];
      }
    }
    const double length = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    for (int k = 0; k < 3; ++k)
    {
      normals[3 * v + k] = length > 0.0 ? out[k] / length : m[k];
    }
  }
}
} // namespace mgm
