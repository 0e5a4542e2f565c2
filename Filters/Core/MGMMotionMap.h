// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMMotionMap.h
 * @brief The motion mapping of paper 4.2 as one object: built on a reference shape (nodes,
 * their particles), applied to the particles of any frame.
 *
 * A node's motion depends only on its reference position and on its particle set (a
 * cluster's RBF system and shape matching depend on the set alone), so the function can be
 * built for any subset of the nodes: vtkMGMMotionMap builds it for the whole mesh,
 * vtkMGMTear for the points whose particles a tear changed, with the same parameters.
 */
#ifndef MGMMotionMap_h
#define MGMMotionMap_h

#include "MGMInterpolation.h"
#include "MGMShapeMatching.h"

#include <memory>
#include <string>

namespace mgm
{
enum class MotionMethod
{
  Translation,   ///< the first particle's displacement
  Mean,          ///< eq. 3
  WeightedMean,  ///< eq. 4-5
  Barycentric,   ///< eq. 6
  RBF,           ///< eq. 7 per cluster
  ShapeMatching, ///< eq. 1 per cluster
};

struct MotionParameters
{
  MotionMethod Method = MotionMethod::Mean;
  mgm::Kernel Kernel;
  bool AffineTerm = true;
  ShapeMatchingMode Mode = ShapeMatchingMode::Rigid;
  double Beta = 0.5;
};

class MotionFunction
{
public:
  /// Build for the nodes at `nodes` driven by `association` (particle indices), the
  /// particles at `particles`; `omega` (may be null) are shape matching's weights.
  /// Throws mgm::Error for parameters the method refuses.
  void Build(const MotionParameters& parameters,
    const Association& association,
    const double* nodes,
    const double* particles,
    std::size_t numberOfParticles,
    const double* omega);

  /// Moved nodes for the particles at `current`; `nodes` and `particles` as in Build;
  /// with `displacements`, also moved - nodes, in the same pass.
  void Apply(const double* nodes,
    std::size_t numberOfNodes,
    const double* particles,
    const double* current,
    double* moved,
    double* displacements = nullptr) const;

  std::size_t Fallbacks() const;
  std::string FallbackReason() const;

private:
  LinearMapping Linear;
  std::unique_ptr<ShapeMatching> Shape;
};
} // namespace mgm

#endif
