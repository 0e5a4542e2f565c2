// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkMGMTearInput.h
 * @brief Private: what vtkMGMTear reads from the particles of a time step, once.
 */
#ifndef vtkMGMTearInput_h
#define vtkMGMTearInput_h

#include "MGMTear.h"
#include "vtkMGMPipelineHelpers.h"

#include <string>
#include <vector>

class vtkPointSet;

namespace mgm
{
namespace vtk
{
/// A time step's particles for the timeline, extracted once: their positions in rest order
/// (missing ones stay at rest), the motion model's intact links (lines) and broken links,
/// and shape matching's omega, read when the timeline asks for it.
struct TearInput
{
  ParticleFrame Frame;
  std::vector<double> BrokenLinks; ///< (particle id A, particle id B, time) triples

  /// Empty, or the message: the particles, or a BrokenLinks array that is not 3 numbers a link.
  std::string Extract(vtkPointSet* particles, const Particles& rest, bool brokenLinkEvents);
  /// The lines of a polydata's particles as links between rest indices.
  std::vector<ParticlePair> IntactLinks(vtkPointSet* particles) const;
  /// Shape matching's omega in rest order (empty when the array is absent); throws
  /// mgm::Error for a bad weight.
  std::vector<double> Omega(vtkPointSet* particles,
    const std::string& name,
    std::size_t restSize) const;
};
} // namespace vtk
} // namespace mgm

#endif
