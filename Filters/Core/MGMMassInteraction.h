// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMMassInteraction.h
 * @brief A small mass-interaction network in the spirit of CORDIS-ANIMA (paper 3.1).
 *
 * Point masses and links between them (a damped spring with a rest length, which may
 * break past an elongation and may yield plastically), gravity, a floor, and driven
 * points (fixed, or moving with a prescribed translation and rotation). Integrated with
 * velocity Verlet (leapfrog, symplectic, second order) at a fixed step, refused beyond
 * its stability bound. Every step is computed link by link, then mass by mass through
 * a precomputed incidence list, so the result does not depend on the number of threads.
 */
#ifndef MGMMassInteraction_h
#define MGMMassInteraction_h

#include "MGMMassContact.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <istream>
#include <string>
#include <vector>

namespace mgm
{
struct MassLink
{
  std::int64_t A = 0, B = 0;
  double Stiffness = 0.0;          ///< N/m, >= 0
  double Damping = 0.0;            ///< N s/m, >= 0, along the link
  double RestLength = -1.0;        ///< < 0: the distance at the start
  double BreakingElongation = 0.0; ///< |length / rest - 1| beyond it breaks the link; <= 0: never
  double PlasticYield = 0.0;       ///< |elongation| beyond it moves the rest length; <= 0: elastic
};

/// A prescribed motion: x(t) = c + R(axis, w t) (x0 - c) + v t. All zero: a fixed point.
/// At Until the masses it drives stop (velocity 0) and are released: they move freely.
struct MassDrive
{
  double Until = 1e300; ///< s
  double Velocity[3] = { 0, 0, 0 };
  double AngularVelocity = 0.0; ///< rad/s about Axis through Center
  double Axis[3] = { 1, 0, 0 };
  double Center[3] = { 0, 0, 0 };
};

struct MassNetwork
{
  std::vector<double> Positions;  ///< xyz per mass
  std::vector<double> Velocities; ///< xyz per mass; empty: at rest
  std::vector<double> Masses;     ///< kg, > 0
  std::vector<int> DriveOfMass;   ///< -1: free; else an index into Drives. Empty: all free
  std::vector<MassDrive> Drives;
  std::vector<MassLink> Links;
  double Gravity[3] = { 0, 0, 0 };
  double Drag = 0.0;  ///< N s/m: a viscous friction of every free mass against the still air
  bool Floor = false; ///< a penalty floor below which masses are pushed back up along z
  double FloorHeight = 0.0;
  double FloorStiffness = 1e4;
  double FloorDamping = 100.0;
  ContactLaw Contact; ///< masses closer than its distance push apart (off by default)

  std::size_t Size() const { return Masses.size(); }
};

struct SimulationParameters
{
  double TimeStep = 1e-3;   ///< s
  int StepsPerOutput = 10;  ///< integration steps between two output frames
  int NumberOfOutputs = 60; ///< frames, the first at t = 0
  /// Called after each output frame with the fraction done; returning false stops the
  /// simulation (Simulate then throws). Empty: never called.
  std::function<bool(double)> Progress;
};

struct BrokenLink
{
  std::int64_t A, B;
  double Time; ///< the first output time at which the link is broken
};

struct Motion
{
  std::vector<double> Times;
  std::vector<std::vector<double>> Positions;  ///< per frame, xyz per mass
  std::vector<std::vector<double>> Velocities; ///< per frame
  std::vector<BrokenLink> Broken;              ///< in breaking order
  std::vector<std::vector<char>> Intact;       ///< per frame, per link
};

/**
 * The largest stable time step of the network: 2 / omega_max with omega_max^2 bounding
 * the eigenvalues of M^-1 K (Gershgorin: 2 sum of stiffnesses / mass, the floor's
 * stiffness included, and 12 contacts: the most equal spheres that touch one), and
 * likewise 2 / gamma_max for the damping.
 */
double StabilityBound(const MassNetwork& network);

/// Check the network; throws mgm::Error saying what is wrong (no masses, a negative
/// mass or stiffness, a link to a missing mass, a non-finite or overflowing position,
/// rest length, breaking or yield value, gravity or floor, a time step beyond the
/// stability bound, a run past WorkLimit() or frames past MemoryLimitBytes()).
void CheckNetwork(const MassNetwork& network, const SimulationParameters& parameters);

/// Integrate and return every output frame. Throws as CheckNetwork does.
Motion Simulate(const MassNetwork& network, const SimulationParameters& parameters);

/// Kinetic + spring + floor + contact + gravity potential energy of a state (for tests and
/// diagnostics).
double Energy(const MassNetwork& network,
  const std::vector<double>& positions,
  const std::vector<double>& velocities,
  const std::vector<char>& intact);

/**
 * Read a network from the documented text format (one item per line, `#` comments):
 *   mass X Y Z M [fixed]
 *   link A B STIFFNESS DAMPING [REST_LENGTH [BREAKING_ELONGATION [PLASTIC_YIELD]]]
 *   gravity GX GY GZ
 *   floor HEIGHT [STIFFNESS [DAMPING]]
 *   contact DISTANCE STIFFNESS [DAMPING]
 * Masses are numbered from 0 in order; a negative REST_LENGTH means the initial distance.
 * Throws mgm::Error naming `sourceName` and the line.
 */
MassNetwork ReadMassNetwork(std::istream& input, const std::string& sourceName);
} // namespace mgm

#endif
