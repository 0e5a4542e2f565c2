// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMLinkForces.h
 * @brief The links' forces of the mass-interaction model (CORDIS-ANIMA's visco-elastic
 * links): each link's spring and damping force on its end A (and -F on B), after its
 * break or plastic yield. Four links at a time where the processor has AVX2, with the
 * same operations in the same order on every lane: the same bits as one at a time.
 */
#ifndef MGMLinkForces_h
#define MGMLinkForces_h

#include <cstddef>
#include <cstdint>

namespace mgm
{
/// What the loop over the links reads of a link (40 bytes, not MassLink's 56).
struct HotLink
{
  std::uint32_t A, B;
  double Stiffness, Damping, BreakingElongation, PlasticYield;
};

/// The links' changing state.
struct LinkState
{
  double* Rest;   ///< per link: its rest length (a yield changes it)
  char* Intact;   ///< per link: 0 once broken, for good
  char* BrokeNow; ///< per link: 1 when it broke in this call (with `check`)
};

/**
 * Links [begin, end): their forces on end A into `forces` (3 per link; 0 for a broken
 * link or one of length 0), from positions `x` and velocities `v` (3 per mass). With
 * `check` (after a step) each intact link first breaks past its BreakingElongation
 * (Intact 0, BrokeNow 1) or yields past its PlasticYield (its rest length follows).
 * Returns whether one broke.
 */
bool ComputeLinkForces(const HotLink* hot,
  std::size_t begin,
  std::size_t end,
  const double* x,
  const double* v,
  bool check,
  const LinkState& state,
  double* forces);
/// The same, one link at a time whatever the processor: the reference that
/// ComputeLinkForces gives bit for bit (its test).
bool ComputeLinkForcesOneAtATime(const HotLink* hot,
  std::size_t begin,
  std::size_t end,
  const double* x,
  const double* v,
  bool check,
  const LinkState& state,
  double* forces);
} // namespace mgm

#endif
