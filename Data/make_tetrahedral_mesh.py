# SPDX-License-Identifier: GPL-3.0-or-later
"""Tetrahedralize one of CGAL's surface meshes with vtkMGMTetrahedralize.

The build runs it (Data/CMakeLists.txt) for the elephant and the paper's dragon:
    python3 Data/make_tetrahedral_mesh.py elephant.off build/Data/elephant.vtu
The dragon (ChineseDragon-10kv.off) intersects itself; CGAL repairs it first.
"""
import argparse
import sys
import time

import mgm
from mgm_data import read_cgal_surface, write_vtu


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("surface", help="file name under CGAL's data/meshes/")
    parser.add_argument("output", help=".vtu to write")
    parser.add_argument("--radius-edge-ratio", type=float, default=1.4)
    parser.add_argument("--maximum-volume", type=float, default=0.0)
    args = parser.parse_args()

    start = time.perf_counter()
    tetrahedralize = mgm.vtkMGMTetrahedralize()
    tetrahedralize.SetInputData(read_cgal_surface(args.surface))
    tetrahedralize.SetRadiusEdgeRatio(args.radius_edge_ratio)
    tetrahedralize.SetMaximumVolume(args.maximum_volume)
    tetrahedralize.Update()
    grid = tetrahedralize.GetOutput()
    if grid.GetNumberOfCells() == 0:
        sys.exit("no tetrahedra were made from " + args.surface)
    write_vtu(grid, args.output)
    print("%s: %d points, %d tetrahedra (%d intersecting pairs repaired) in %.1f s -> %s" % (
        args.surface, grid.GetNumberOfPoints(), grid.GetNumberOfCells(),
        tetrahedralize.GetNumberOfRepairedIntersections(), time.perf_counter() - start, args.output))


if __name__ == "__main__":
    main()
