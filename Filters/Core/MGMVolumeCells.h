// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MGMVolumeCells.h
 * @brief Cells of fixed-size types as VolumeCells (their faces), filled in parallel.
 *
 * The graph over cells of the paper (4.1.1) and the tear (4.3) see every volumetric cell
 * through its faces. For cells of fixed-size types (tetrahedra, hexahedra, wedges,
 * pyramids, their quadratic kin) each type's faces are a table of local point indices,
 * read once per type by the caller; the cells are then laid out by prefix sums and
 * filled in parallel.
 */
#ifndef MGMVolumeCells_h
#define MGMVolumeCells_h

#include "MGMCellGraph.h"

#include <cstdint>
#include <vector>

namespace mgm
{
/// The faces of a cell type as local point indices, and the points a cell of it has;
/// no faces: not a volumetric type (its cells are left out).
struct CellTypeFaces
{
  std::vector<std::vector<int>> Faces;
  std::size_t Points = 0;
};

/// The mean of the distinct points among `ids` (sorted and made unique here), summed in
/// ascending id order: a cell's centroid, the same whichever way its points are listed.
void DistinctPointsCentroid(std::vector<std::int64_t>& ids, const double* points, double* centroid);

/**
 * The volumetric cells among `numberOfCells` cells of fixed-size types: cell c has type
 * types[c] (an index into `tables`) and the points connectivity[offsets[c] ..
 * offsets[c+1]). Fills `cells` (its NumberOfPoints set by the caller), the index of each
 * kept cell. Returns -1, or the first cell whose number of points is not its type's (then the
 * outputs are unspecified).
 */
template<typename Id>
std::int64_t FixedSizeVolumeCells(const unsigned char* types,
  const Id* offsets,
  const Id* connectivity,
  std::size_t numberOfCells,
  const std::vector<CellTypeFaces>& tables,
  VolumeCells& cells,
  std::vector<std::int64_t>& cellIds);

/// The centroid of each cell of `cells` (xyz, in `centroids`): DistinctPointsCentroid of
/// its points, in parallel. Volume nodes of the flood stand at them (paper 4.1.1).
void VolumeCentroids(const VolumeCells& cells,
  const double* points,
  std::vector<double>& centroids);
} // namespace mgm

#endif
