# SPDX-License-Identifier: GPL-3.0-or-later
"""Write the hexahedral beam Data/beam.vtu (the paper's Figure 9 kind of mesh).

    python3 Data/make_beam.py Data/beam.vtu

A 10 x 2 x 2 box along x, 20 x 4 x 4 hexahedra (VTK_HEXAHEDRON, not voxels).
"""
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid

from mgm_data import write_vtu


def make_beam(length=10.0, width=2.0, cells=(20, 4, 4)):
    nx, ny, nz = cells
    spacing = (length / nx, width / ny, width / nz)
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for k in range(nz + 1):
        for j in range(ny + 1):
            for i in range(nx + 1):
                points.InsertNextPoint(i * spacing[0], j * spacing[1] - width / 2, k * spacing[2] - width / 2)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)

    def pid(i, j, k):
        return i + (nx + 1) * (j + (ny + 1) * k)

    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                grid.InsertNextCell(VTK_HEXAHEDRON, 8, [
                    pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                    pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1)])
    return grid


if __name__ == "__main__":
    write_vtu(make_beam(), sys.argv[1] if len(sys.argv) > 1 else "beam.vtu")
