# SPDX-License-Identifier: GPL-3.0-or-later
"""Small meshes of every volumetric cell type, built here for the tests."""
import itertools

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_POLYHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE,
                                           vtkUnstructuredGrid)

HEX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def _grid(n):
    nx, ny, nz = n
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for k, j, i in itertools.product(range(nz + 1), range(ny + 1), range(nx + 1)):
        points.InsertNextPoint(i * 1.0, j * 0.8, k * 0.9)

    def pid(i, j, k):
        return i + (nx + 1) * (j + (ny + 1) * k)

    cubes = []
    for k, j, i in itertools.product(range(nz), range(ny), range(nx)):
        cubes.append([pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                      pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1)])
    return points, cubes


def mesh_of(cell_type, n=(4, 3, 2)):
    """A box of cubes, each as 1 hexahedron, 1 polyhedron, 2 wedges, 6 pyramids (around
    an added centre point) or 6 tetrahedra."""
    points, cubes = _grid(n)
    grid = vtkUnstructuredGrid()
    for v in cubes:
        if cell_type == VTK_HEXAHEDRON:
            grid.InsertNextCell(VTK_HEXAHEDRON, 8, v)
        elif cell_type == VTK_POLYHEDRON:
            stream = [6]
            for face in HEX_FACES:
                stream += [4] + [v[i] for i in face]
            ids = vtkIdList()
            for x in stream:
                ids.InsertNextId(x)
            grid.InsertNextCell(VTK_POLYHEDRON, ids)
        elif cell_type == VTK_WEDGE:
            grid.InsertNextCell(VTK_WEDGE, 6, [v[0], v[1], v[2], v[4], v[5], v[6]])
            grid.InsertNextCell(VTK_WEDGE, 6, [v[0], v[2], v[3], v[4], v[6], v[7]])
        elif cell_type == VTK_PYRAMID:
            centre = [sum(points.GetPoint(i)[c] for i in v) / 8 for c in range(3)]
            apex = points.InsertNextPoint(*centre)
            for face in HEX_FACES:  # faces oriented outwards: the apex is inside
                base = [v[i] for i in face]
                grid.InsertNextCell(VTK_PYRAMID, 5, base[::-1] + [apex])
        elif cell_type == VTK_TETRA:
            ring = [1, 2, 3, 7, 4, 5]
            for t in range(6):
                grid.InsertNextCell(VTK_TETRA, 4, [v[0], v[6], v[ring[t]], v[ring[(t + 1) % 6]]])
    grid.SetPoints(points)
    return grid


def vertex_edges(grid):
    """Adjacency of the vertices through the cells' edges, from VTK's cell API."""
    neighbours = [set() for _ in range(grid.GetNumberOfPoints())]
    for c in range(grid.GetNumberOfCells()):
        cell = grid.GetCell(c)
        for e in range(cell.GetNumberOfEdges()):
            ids = cell.GetEdge(e).GetPointIds()
            a, b = ids.GetId(0), ids.GetId(1)
            neighbours[a].add(b)
            neighbours[b].add(a)
    return neighbours


def cell_faces_neighbours(grid):
    """Adjacency of the cells through shared faces (VTK's GetCellNeighbors)."""
    neighbours = []
    for c in range(grid.GetNumberOfCells()):
        cell = grid.GetCell(c)
        found = set()
        for f in range(cell.GetNumberOfFaces()):
            others = vtkIdList()
            grid.GetCellNeighbors(c, cell.GetFace(f).GetPointIds(), others)
            found.update(others.GetId(i) for i in range(others.GetNumberOfIds()))
        neighbours.append(found)
    return neighbours
