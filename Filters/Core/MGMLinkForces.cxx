// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMLinkForces.h"

#include <cmath>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define MGM_LINK_FORCES_AVX2 1
#endif

namespace mgm
{
namespace
{
/// Link k's break or yield from its length (with `check`); false when it broke.
inline bool Survives(const HotLink& l, std::size_t k, double length, bool check, const LinkState& s)
{
  if (check && s.Rest[k] > 0.0 && (l.BreakingElongation > 0.0 || l.PlasticYield > 0.0))
  {
    const double elongation = length / s.Rest[k] - 1.0;
    if (l.BreakingElongation > 0.0 && std::abs(elongation) > l.BreakingElongation)
    {
      s.Intact[k] = 0;
      s.BrokeNow[k] = 1;
      return false;
    }
    if (l.PlasticYield > 0.0 && std::abs(elongation) > l.PlasticYield)
    {
      s.Rest[k] = length / (1.0 + std::copysign(l.PlasticYield, elongation));
    }
  }
  return true;
}

} // namespace

bool ComputeLinkForcesOneAtATime(const HotLink* hot,
  std::size_t begin,
  std::size_t end,
  const double* x,
  const double* v,
  bool check,
  const LinkState& s,
  double* forces)
{
  bool any = false;
  for (std::size_t k = begin; k < end; ++k)
  {
    const HotLink& l = hot[k];
    double* f = &forces[3 * k];
    f[0] = f[1] = f[2] = 0.0;
    if (!s.Intact[k])
    {
      continue;
    }
    const std::size_t a = 3 * static_cast<std::size_t>(l.A), b = 3 * static_cast<std::size_t>(l.B);
    const double d[3] = { x[b] - x[a], x[b + 1] - x[a + 1], x[b + 2] - x[a + 2] };
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!Survives(l, k, length, check, s))
    {
      any = true;
      continue;
    }
    if (length == 0.0)
    {
      continue;
    }
    double closing = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      closing += (v[b + c] - v[a + c]) * d[c] / length;
    }
    const double magnitude = l.Stiffness * (length - s.Rest[k]) + l.Damping * closing;
    for (int c = 0; c < 3; ++c)
    {
      f[c] = magnitude * d[c] / length; // on A, towards B when stretched
    }
  }
  return any;
}

namespace
{
#ifdef MGM_LINK_FORCES_AVX2
/// Four links a lane each: the divisions and the square root, the loop's cost, in vector
/// registers; the rare break or yield per lane as one at a time does it.
__attribute__((target("avx2"))) bool FourAtATime(const HotLink* hot,
  std::size_t begin,
  std::size_t end,
  const double* x,
  const double* v,
  bool check,
  const LinkState& s,
  double* forces)
{
  bool any = false;
  std::size_t k = begin;
  for (; k + 4 <= end; k += 4)
  {
    alignas(32) double xa[3][4], xb[3][4], va[3][4], vb[3][4], stiffness[4], damping[4];
    for (int j = 0; j < 4; ++j)
    {
      const HotLink& l = hot[k + j];
      const std::size_t a = 3 * static_cast<std::size_t>(l.A),
                        b = 3 * static_cast<std::size_t>(l.B);
      for (int c = 0; c < 3; ++c)
      {
        xa[c][j] = x[a + c];
        xb[c][j] = x[b + c];
        va[c][j] = v[a + c];
        vb[c][j] = v[b + c];
      }
      stiffness[j] = l.Stiffness;
      damping[j] = l.Damping;
    }
    __m256d d[3];
    for (int c = 0; c < 3; ++c)
    {
      d[c] = _mm256_sub_pd(_mm256_load_pd(xb[c]), _mm256_load_pd(xa[c]));
    }
    const __m256d length = _mm256_sqrt_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(d[0], d[0]), _mm256_mul_pd(d[1], d[1])),
        _mm256_mul_pd(d[2], d[2])));
    alignas(32) double lengths[4];
    _mm256_store_pd(lengths, length);
    bool acts[4];
    for (int j = 0; j < 4; ++j)
    {
      acts[j] = s.Intact[k + j] != 0;
      if (acts[j] && !Survives(hot[k + j], k + j, lengths[j], check, s))
      {
        any = true;
        acts[j] = false;
      }
      acts[j] = acts[j] && lengths[j] != 0.0;
    }
    __m256d closing = _mm256_setzero_pd();
    for (int c = 0; c < 3; ++c)
    {
      closing = _mm256_add_pd(closing,
        _mm256_div_pd(
          _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(vb[c]), _mm256_load_pd(va[c])), d[c]),
          length));
    }
    const __m256d magnitude = _mm256_add_pd(
      _mm256_mul_pd(_mm256_load_pd(stiffness), _mm256_sub_pd(length, _mm256_loadu_pd(s.Rest + k))),
      _mm256_mul_pd(_mm256_load_pd(damping), closing));
    alignas(32) double f[3][4];
    for (int c = 0; c < 3; ++c)
    {
      _mm256_store_pd(f[c], _mm256_div_pd(_mm256_mul_pd(magnitude, d[c]), length));
    }
    for (int j = 0; j < 4; ++j)
    {
      for (int c = 0; c < 3; ++c)
      {
        forces[3 * (k + j) + c] = acts[j] ? f[c][j] : 0.0;
      }
    }
  }
  return ComputeLinkForcesOneAtATime(hot, k, end, x, v, check, s, forces) || any;
}
#endif
} // namespace

bool ComputeLinkForces(const HotLink* hot,
  std::size_t begin,
  std::size_t end,
  const double* x,
  const double* v,
  bool check,
  const LinkState& state,
  double* forces)
{
#ifdef MGM_LINK_FORCES_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2)
  {
    return FourAtATime(hot, begin, end, x, v, check, state, forces);
  }
#endif
  return ComputeLinkForcesOneAtATime(hot, begin, end, x, v, check, state, forces);
}

} // namespace mgm
