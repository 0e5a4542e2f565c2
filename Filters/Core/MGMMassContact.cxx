// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMMassContact.h"

#include "MGMGeometry.h"

#include <algorithm>
#include <cmath>

namespace mgm
{
MassContacts::Cell MassContacts::Key(std::int64_t x, std::int64_t y, std::int64_t z)
{
  constexpr std::uint64_t bits = (1u << 21) - 1;
  return ((static_cast<std::uint64_t>(x) & bits) << 42) |
         ((static_cast<std::uint64_t>(y) & bits) << 21) | (static_cast<std::uint64_t>(z) & bits);
}

std::array<std::int64_t, 3> MassContacts::CellOf(const double* p) const
{
  // clamped before the conversion: a coordinate of 1e126 over a small distance is no int64
  // (cells that far apart share keys, and the distance test tells their masses apart)
  auto cell = [this](double x)
  { return static_cast<std::int64_t>(std::clamp(std::floor(x / this->Law.Distance), -4e15, 4e15)); };
  return { cell(p[0]), cell(p[1]), cell(p[2]) };
}

std::size_t MassContacts::BucketOf(Cell c) const
{
  // Fibonacci hashing: the top bits of the key times 2^64 / golden ratio
  return static_cast<std::size_t>((c * 0x9E3779B97F4A7C15ull) >> this->Shift);
}

void MassContacts::Locate(const double* x, std::size_t n)
{
  std::size_t buckets = 2;
  this->Shift = 63;
  while (buckets < 2 * n)
  {
    buckets *= 2;
    --this->Shift;
  }
  this->Cells.resize(n);
  this->Keys.resize(n);
  this->BucketOffsets.assign(buckets + 1, 0);
  this->Order.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    this->Cells[i] = this->CellOf(&x[3 * i]);
    this->Keys[i] = Key(this->Cells[i][0], this->Cells[i][1], this->Cells[i][2]);
    ++this->BucketOffsets[this->BucketOf(this->Keys[i]) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b)
  {
    this->BucketOffsets[b + 1] += this->BucketOffsets[b];
  }
  std::vector<std::uint32_t> fill(this->BucketOffsets.begin(), this->BucketOffsets.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
  {
    this->Order[fill[this->BucketOf(this->Keys[i])]++] = static_cast<std::uint32_t>(i);
  }
}

template<typename Visit>
void MassContacts::ForNeighbours(std::size_t i, Visit visit) const
{
  const auto& c = this->Cells[i];
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz)
      {
        const Cell near = Key(c[0] + dx, c[1] + dy, c[2] + dz);
        const std::size_t b = this->BucketOf(near);
        for (std::uint32_t k = this->BucketOffsets[b]; k < this->BucketOffsets[b + 1]; ++k)
        {
          const std::uint32_t j = this->Order[k];
          if (j != i && this->Keys[j] == near) // (other cells share the bucket)
          {
            visit(j);
          }
        }
      }
}

void MassContacts::AddForce(std::size_t i, const double* x, const double* v, double f[3]) const
{
  const ContactLaw& law = this->Law;
  this->ForNeighbours(i,
    [&](std::size_t j)
    {
      const double d[3] = {
        x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]
      };
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (r >= law.Distance || r == 0.0)
      {
        return;
      }
      double closing = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        closing += (v[3 * i + c] - v[3 * j + c]) * d[c];
      }
      closing /= r;
      const double push = std::max(0.0, law.Stiffness * (law.Distance - r) + law.Damping * closing);
      for (int c = 0; c < 3; ++c)
      {
        f[c] -= push * d[c] / r; // away from j
      }
    });
}

double MassContacts::Energy(const double* x) const
{
  double energy = 0.0;
  for (std::size_t i = 0; i < this->Cells.size(); ++i)
  {
    this->ForNeighbours(i,
      [&](std::size_t j)
      {
        const double r = Distance(&x[3 * i], &x[3 * j]);
        if (j > i && r < this->Law.Distance)
        {
          energy += 0.5 * this->Law.Stiffness * (this->Law.Distance - r) * (this->Law.Distance - r);
        }
      });
  }
  return energy;
}
} // namespace mgm
