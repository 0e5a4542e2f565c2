// SPDX-License-Identifier: GPL-3.0-or-later
// The per-frame product of the linear mappings (paper 4.2, eq. 3-7): every node moves by
// the sum of its coefficients times its particles' displacements. The loop reads 88 bytes
// and writes 48 a node (K = 4): what bounds it is the memory, once the sums cost little.
#include "MGMError.h"
#include "MGMInterpolation.h"

#include <omp.h>

#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define MGM_APPLY_MAPPING_AVX2 1
#endif

namespace mgm
{
namespace
{
/// Node `node`: x = x_ref + d and x - x_ref, d summed over its particles in order.
inline void MoveNode(const std::int64_t* ids,
  const double* coefficients,
  int width,
  const double* delta,
  const double* reference,
  std::int64_t node,
  double* moved,
  double* displacements)
{
  double d[3] = { 0.0, 0.0, 0.0 };
  for (int k = 0; k < width; ++k)
  {
    const std::int64_t j = ids[node * width + k];
    if (j >= 0)
    {
      const double c = coefficients[node * width + k];
      d[0] += c * delta[3 * j];
      d[1] += c * delta[3 * j + 1];
      d[2] += c * delta[3 * j + 2];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    moved[3 * node + a] = reference[3 * node + a] + d[a];
  }
  if (displacements) // as Difference(moved, reference) gives them, in the same pass
  {
    for (int a = 0; a < 3; ++a)
    {
      displacements[3 * node + a] = moved[3 * node + a] - reference[3 * node + a];
    }
  }
}

/// The particles' displacements, one padding value after them (the four-wide loads of
/// the last particle read it).
std::vector<double> Displacements(const LinearMapping& mapping,
  const double* referenceParticles,
  const double* currentParticles)
{
  const std::int64_t particles = mapping.NumberOfParticles;
  std::vector<double> delta(3 * particles + 1, 0.0);
  for (std::int64_t i = 0; i < 3 * particles; ++i)
  {
    delta[i] = currentParticles[i] - referenceParticles[i];
  }
  return delta;
}

#ifdef MGM_APPLY_MAPPING_AVX2
/// Nodes [4 b, 4 b + 4) of blocks [begin, end): each node's sum in one register
/// (x, y, z and a lane unused), its terms added in the order of MoveNode, with neither
/// fused multiply-add (the file is compiled with -ffp-contract=off) nor reordering; then
/// the four sums laid out as 12 coordinates, the moved points and displacements written
/// 4 doubles at a time.
__attribute__((target("avx2"))) void FourNodesAtATime(const std::int64_t* ids,
  const double* coefficients,
  int width,
  const double* delta,
  const double* reference,
  std::int64_t begin,
  std::int64_t end,
  double* moved,
  double* displacements)
{
  for (std::int64_t b = begin; b < end; ++b)
  {
    const std::int64_t node = 4 * b;
    __m256d d[4];
    for (int i = 0; i < 4; ++i)
    {
      const std::int64_t* nodeIds = ids + (node + i) * width;
      const double* c = coefficients + (node + i) * width;
      __m256d sum = _mm256_setzero_pd();
      for (int k = 0; k < width; ++k)
      {
        if (nodeIds[k] >= 0)
        {
          sum = _mm256_add_pd(
            sum, _mm256_mul_pd(_mm256_set1_pd(c[k]), _mm256_loadu_pd(delta + 3 * nodeIds[k])));
        }
      }
      d[i] = sum;
    }
    // (x0 y0 z0 x1) (y1 z1 x2 y2) (z2 x3 y3 z3)
    const __m256d out[3] = { _mm256_blend_pd(d[0], _mm256_permute4x64_pd(d[1], 0x00), 0x8),
      _mm256_blend_pd(_mm256_permute4x64_pd(d[1], 0x09), _mm256_permute4x64_pd(d[2], 0x40), 0xC),
      _mm256_blend_pd(_mm256_permute4x64_pd(d[2], 0x02), _mm256_permute4x64_pd(d[3], 0x90), 0xE) };
    for (int v = 0; v < 3; ++v)
    {
      const __m256d r = _mm256_loadu_pd(reference + 3 * node + 4 * v);
      const __m256d x = _mm256_add_pd(r, out[v]);
      _mm256_storeu_pd(moved + 3 * node + 4 * v, x);
      if (displacements)
      {
        _mm256_storeu_pd(displacements + 3 * node + 4 * v, _mm256_sub_pd(x, r));
      }
    }
  }
}
#endif
} // namespace

void ApplyLinearMappingOneAtATime(const LinearMapping& mapping,
  const double* referenceNodes,
  std::size_t numberOfNodes,
  const double* referenceParticles,
  const double* currentParticles,
  double* movedNodes,
  double* displacements)
{
  const std::vector<double> delta = Displacements(mapping, referenceParticles, currentParticles);
  for (std::int64_t node = 0; node < static_cast<std::int64_t>(numberOfNodes); ++node)
  {
    MoveNode(mapping.Ids.data(),
      mapping.Coefficients.data(),
      mapping.Width,
      delta.data(),
      referenceNodes,
      node,
      movedNodes,
      displacements);
  }
}

void ApplyLinearMapping(const LinearMapping& mapping,
  const double* referenceNodes,
  std::size_t numberOfNodes,
  const double* referenceParticles,
  const double* currentParticles,
  double* movedNodes,
  double* displacements)
{
  // The particles' displacements once per frame; then one streaming pass over the nodes.
  const std::vector<double> delta = Displacements(mapping, referenceParticles, currentParticles);
  const int width = mapping.Width;
  const std::int64_t* ids = mapping.Ids.data();
  const double* coefficients = mapping.Coefficients.data();
  const std::int64_t n = static_cast<std::int64_t>(numberOfNodes);
  std::int64_t done = 0; // the nodes of the four-wide blocks
#ifdef MGM_APPLY_MAPPING_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2)
  {
    const std::int64_t blocks = n / 4;
#pragma omp parallel if (n > ParallelThreshold)
    {
      // a contiguous run of blocks per thread, as schedule(static) gives nodes
      const std::int64_t threads = omp_get_num_threads(), me = omp_get_thread_num();
      FourNodesAtATime(ids,
        coefficients,
        width,
        delta.data(),
        referenceNodes,
        blocks * me / threads,
        blocks * (me + 1) / threads,
        movedNodes,
        displacements);
    }
    done = 4 * blocks;
  }
#endif
#pragma omp parallel for schedule(static) if (n - done > ParallelThreshold)
  for (std::int64_t node = done; node < n; ++node)
  {
    MoveNode(
      ids, coefficients, width, delta.data(), referenceNodes, node, movedNodes, displacements);
  }
}

void Difference(const double* a, const double* b, std::size_t n, double* out)
{
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count > 3 * ParallelThreshold)
  for (std::int64_t i = 0; i < count; ++i)
  {
    out[i] = a[i] - b[i];
  }
}
} // namespace mgm
