// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMMassContact.h
 * @brief Contact between the masses of a network: CORDIS-ANIMA's conditional "buffer"
 * interaction (paper 3.1), so that the pieces of a broken network do not pass through
 * each other.
 *
 * Two masses closer than the contact distance d are pushed apart by a damped spring,
 * K (d - r) + C (closing speed), never pulled (the force is clamped at 0); farther
 * apart, nothing. Any pair acts, linked or not: the masses of a lattice of spacing s
 * with d < s touch none at rest. Pairs are found through a grid of cells of size d,
 * hashed into buckets and counting-sorted once per step (O(n)); each mass sums its own
 * contacts in a fixed order, so the forces do not depend on the number of threads, and
 * those of a pair are opposite bit for bit.
 */
#ifndef MGMMassContact_h
#define MGMMassContact_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace mgm
{
struct ContactLaw
{
  double Distance = 0.0;  ///< m; <= 0: no contact
  double Stiffness = 0.0; ///< N/m, >= 0
  double Damping = 0.0;   ///< N s/m, >= 0
};

class MassContacts
{
public:
  explicit MassContacts(const ContactLaw& law)
    : Law(law)
  {
  }

  /// Sort `n` masses at `x` (xyz) into the grid; before the forces of a step.
  void Locate(const double* x, std::size_t n);
  /// Add to f the contact forces on mass i (positions x, velocities v as located).
  void AddForce(std::size_t i, const double* x, const double* v, double f[3]) const;
  /// The contacts' potential energy, 1/2 K (d - r)^2 per touching pair (after Locate).
  double Energy(const double* x) const;

private:
  /// A cell's coordinates, 21 bits each (cells 2^21 apart share a key; the distance
  /// test then tells their masses apart).
  using Cell = std::uint64_t;
  static Cell Key(std::int64_t x, std::int64_t y, std::int64_t z);
  std::array<std::int64_t, 3> CellOf(const double* p) const;
  std::size_t BucketOf(Cell c) const;
  /// Calls visit(j) for every mass j != i in the 27 cells around mass i, in order.
  template<typename Visit>
  void ForNeighbours(std::size_t i, Visit visit) const;

  ContactLaw Law;
  std::vector<std::array<std::int64_t, 3>> Cells; ///< per mass
  std::vector<Cell> Keys;                         ///< per mass
  std::vector<std::uint32_t> BucketOffsets;       ///< per bucket (a power of 2), into Order
  std::vector<std::uint32_t> Order;               ///< masses by bucket, ascending in each
  int Shift = 63;                                 ///< 64 - log2(buckets)
};
} // namespace mgm

#endif
