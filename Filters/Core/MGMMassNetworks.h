// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMMassNetworks.h
 * @brief Mass-interaction networks built from a volume, and the ready-made scenarios
 * (paper 3.1: a meshless motion to map).
 *
 * - A lattice of spacing h over a box, keeping the points inside the volume; every point
 *   linked to its 26 lattice neighbours (and up to 2 spacings when that makes fewer
 *   than 6 links).
 * - Samples drawn (seeded) inside the volume, each linked to its k nearest.
 * - Scenarios on the network's bounding box (long axis = its largest extent): pull apart,
 *   drop on a floor, twist, plastic bend, shatter (see vtkMGMMassInteractionSource).
 * The inside test and the nearest-neighbour search are given by the caller (the VTK
 * wrapper passes a cell locator and a point locator), so the same builders serve the
 * source, the tests and the benchmark. Each builder estimates its memory first
 * (CheckMemory) and throws mgm::Error past the limit.
 */
#ifndef MGMMassNetworks_h
#define MGMMassNetworks_h

#include "MGMMassInteraction.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace mgm
{
/// Whether a point (xyz) lies in the volume to fill.
using InsideTest = std::function<bool(const double* x)>;
/// For every point of `points` (xyz), the ids of its `count` nearest points (itself
/// included), nearest first.
using NearestPoints =
  std::function<std::vector<std::vector<std::int64_t>>(const std::vector<double>& points,
    int count)>;

/// Lattice points of spacing h over `box` (xmin, xmax, ymin, ymax, zmin, zmax), counted in
/// double (it may not fit an integer).
double LatticePointCount(const double box[6], double spacing);

/// Masses `mass` on the lattice points of `box` inside the volume, linked to their 26
/// neighbours with links like `prototype`; a mass with fewer than 6 such links (which
/// resist no bending: it would flop) also to the points up to 2 spacings away.
void BuildLatticeNetwork(const double box[6],
  double spacing,
  const InsideTest& inside,
  const MassLink& prototype,
  double mass,
  MassNetwork& network);

/// `samples` masses drawn uniformly (std::mt19937 seeded with `seed`) in `box` inside the
/// volume, each linked to its `neighbours` nearest. Throws when the volume refuses 1000
/// draws per sample.
void BuildSampledNetwork(const double box[6],
  int samples,
  int neighbours,
  int seed,
  const InsideTest& inside,
  const NearestPoints& nearest,
  const MassLink& prototype,
  double mass,
  MassNetwork& network);

enum class MassScenario
{
  Custom = 0, ///< the network as it is
  PullApart = 1,
  Drop = 2,
  Twist = 3,
  PlasticBend = 4,
  Shatter = 5,
};

/// Drive the network for a scenario of `duration` seconds; `layer` is the thickness of
/// the end layers that are driven (half the lattice spacing). Shatter cuts the network
/// into `fragments` pieces drawn with `seed` (CutIntoFragments).
void ApplyScenario(MassScenario scenario,
  double layer,
  double duration,
  MassNetwork& network,
  int fragments = 5,
  int seed = 2012);

/**
 * A brittle network that breaks into `fragments` pieces: the masses go to the nearest of
 * `fragments` masses drawn with `seed` (std::mt19937, so the same on every platform),
 * a mass with fewer than 4 links into its piece to the piece it has the most links into
 * (else it would hang by a hinge once the others break); the links between two pieces
 * break past 1 % elongation, the others never. Contact
 * (MGMMassContact.h) keeps the pieces from passing through each other: at 0.9 times the
 * shortest link when the network has none, with the links' mean stiffness and damping.
 * Returns each mass's piece.
 */
std::vector<int> CutIntoFragments(int fragments, int seed, MassNetwork& network);
} // namespace mgm

#endif
