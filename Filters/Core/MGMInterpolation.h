// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMInterpolation.h
 * @brief Displacement fields that are linear in the particles' displacements (paper 4.2.2).
 *
 * Weighted mean (eq. 4-5), barycentric (eq. 6) and radial basis functions with an affine
 * term (eq. 7) all give, for each vertex, D(x) = sum_j c_j(x) (p_j^t - p_j^ref): the
 * coefficients depend only on the reference shape. They are computed once (an RBF system
 * is factorised once per cluster) and every frame is then one sparse product.
 */
#ifndef MGMInterpolation_h
#define MGMInterpolation_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mgm
{
enum class KernelType
{
  Gaussian,            ///< exp(-(e r)^2)
  ShiftedLog,          ///< log(1 + (e r)^2)
  Multiquadric,        ///< sqrt(1 + (e r)^2)
  InverseQuadratic,    ///< 1 / (1 + (e r)^2)
  InverseMultiquadric, ///< 1 / sqrt(1 + (e r)^2)
  ThinPlateSpline,     ///< r^2 log r (0 at r = 0); no shape parameter
  Custom,              ///< Kernel::Function, given by the caller (another library's kernel)
};

/// phi(r) of eq. 4-7. Evaluated only where coefficients are built (at rest, or at the
/// reference frame), never per frame: a custom function costs nothing in the animation.
struct Kernel
{
  KernelType Type = KernelType::Gaussian;
  double Shape = 1.0; ///< e, in 1 / length units
  /// Custom: phi(r), the shape parameter already applied; thread-safe.
  std::function<double(double)> Function;
  bool CustomDecreasing = false; ///< Custom: whether phi decreases on R+
  std::string CustomName;        ///< Custom: its name in messages
  double operator()(double r) const;
  /// Whether phi decreases from R+ to R+ (what the weighted mean of eq. 4 needs).
  bool Decreasing() const;
  const char* Name() const;
};

/// For every node, Width (particle index, coefficient) pairs, -1 padded.
struct LinearMapping
{
  int Width = 0;
  std::vector<std::int64_t> Ids;
  std::vector<double> Coefficients;
  std::int64_t NumberOfParticles = 0; ///< 1 + the largest particle index used
  std::size_t Fallbacks = 0;          ///< nodes (or clusters) that fell back to the mean
  std::string FallbackReason;         ///< the first fallback, said plainly
};

/// The association of the geometrical mapping: Width particle indices per node, -1 padded.
struct Association
{
  const std::int64_t* Ids = nullptr;
  std::size_t NumberOfNodes = 0;
  int Width = 0;
};

/// Eq. 3: the mean of the node's particles (Translation: the first only).
LinearMapping MeanMapping(const Association& association, bool firstOnly);

/// Eq. 4-5: weights phi(|p_j - x|) normalised to sum 1. Throws mgm::Error for a kernel
/// that is not decreasing. A node whose weights all vanish falls back to the mean.
LinearMapping WeightedMeanMapping(const Association& association,
  const double* nodes,
  const double* particles,
  const Kernel& kernel);

/// Eq. 6: barycentric coordinates of the node in the tetrahedron of its first 4
/// non-coplanar particles (outside it they extrapolate). Fewer than 4 non-coplanar
/// particles: the mean of the particles (counted in Fallbacks).
LinearMapping BarycentricMapping(const Association& association,
  const double* nodes,
  const double* particles);

/**
 * Eq. 7 per cluster (nodes with the same particle set): D(x) = sum_j l_j phi(|p_j - x|) +
 * a_0 + a . x, the l_j and a solved so that D interpolates the particles' displacements
 * and (with the affine term) sum l_j = sum l_j p_j = 0. Each cluster's system is
 * factorised once. A cluster whose particles cannot carry the affine term (fewer than 4
 * non-coplanar) keeps its constant a_0 (translations stay exact); a singular system
 * (coincident particles) falls back to the mean.
 */
LinearMapping RBFMapping(const Association& association,
  const std::int64_t* clusters,
  const double* nodes,
  const double* particles,
  const Kernel& kernel,
  bool affineTerm);

/// x = x_ref + sum_j c_j (current_j - reference_j), for every node (OpenMP); with
/// `displacements`, also x - x_ref (as Difference gives it) in the same pass. Four nodes
/// at a time where the processor has AVX2 (MGMApplyMapping.cxx), each node's sum in the
/// same order as one at a time: the same bits.
void ApplyLinearMapping(const LinearMapping& mapping,
  const double* referenceNodes,
  std::size_t numberOfNodes,
  const double* referenceParticles,
  const double* currentParticles,
  double* movedNodes,
  double* displacements);
/// ApplyLinearMapping one node at a time, on one thread: the reference of the fast path.
void ApplyLinearMappingOneAtATime(const LinearMapping& mapping,
  const double* referenceNodes,
  std::size_t numberOfNodes,
  const double* referenceParticles,
  const double* currentParticles,
  double* movedNodes,
  double* displacements);
/// out[i] = a[i] - b[i] for n values (OpenMP): the displacements of moved nodes.
void Difference(const double* a, const double* b, std::size_t n, double* out);
} // namespace mgm

#endif
