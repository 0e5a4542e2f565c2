# SPDX-License-Identifier: GPL-3.0-or-later
"""Measures of a torn mesh, computed from its cells' faces, independently of the tear:
the fragments' volumes, the worst dihedral angle of a set of cells, how far the cells'
edges stretched from their rest length, and the pieces of a particle network."""
import math

import numpy
from vtkmodules.util import numpy_support


def _faces(cell):
    """The point ids of each face of a 3D cell (a tetrahedron, a polyhedron, ...)."""
    return [[cell.GetFace(f).GetPointId(k) for k in range(cell.GetFace(f).GetNumberOfPoints())]
            for f in range(cell.GetNumberOfFaces())]


def _outward_normals(points, faces):
    """Unit normals (Newell's) of the faces, turned away from the cell's centre."""
    centre = points[sorted({v for face in faces for v in face})].mean(axis=0)
    normals = []
    for face in faces:
        x = points[face]
        n = numpy.cross(x, numpy.roll(x, -1, axis=0)).sum(axis=0)
        if numpy.dot(n, x.mean(axis=0) - centre) < 0:
            n = -n
        normals.append(n / max(numpy.linalg.norm(n), 1e-300))
    return normals


def cell_volume(points, faces):
    """The volume inside closed faces (the divergence theorem on a fan of each face)."""
    centre = points[sorted({v for face in faces for v in face})].mean(axis=0)
    volume = 0.0
    for face, n in zip(faces, _outward_normals(points, faces)):
        x = points[face] - centre
        for k in range(1, len(face) - 1):
            volume += abs(numpy.dot(x[0], numpy.cross(x[k], x[k + 1]))) / 6.0
    return volume


def worst_dihedral_angle(grid, cells):
    """The smallest interior dihedral angle (degrees) over the given cells of a grid."""
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    worst = 180.0
    for c in cells:
        faces = _faces(grid.GetCell(int(c)))
        normals = _outward_normals(points, faces)
        edges = {}
        for f, face in enumerate(faces):
            for k in range(len(face)):
                edges.setdefault(frozenset((face[k], face[(k + 1) % len(face)])), []).append(f)
        for pair in edges.values():
            if len(pair) == 2:
                cosine = numpy.clip(numpy.dot(normals[pair[0]], normals[pair[1]]), -1.0, 1.0)
                worst = min(worst, 180.0 - math.degrees(math.acos(cosine)))
    return worst


def fragment_volumes(grid):
    """The volume of each fragment (cell data MGM_Fragment), from its cells' faces."""
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    fragment = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("MGM_Fragment"))
    volumes = numpy.zeros(fragment.max() + 1)
    for c in range(grid.GetNumberOfCells()):
        volumes[fragment[c]] += cell_volume(points, _faces(grid.GetCell(c)))
    return volumes


def split_cells(grid):
    """The cells that a tear split: those whose source cell gave more than one."""
    source = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("MGM_SourceCellId"))
    return numpy.nonzero(numpy.bincount(source)[source] > 1)[0]


def edge_stretch(grid, rest_points):
    """For each cell made of original points only (MGM_SourcePointId >= 0), its longest
    edge over its longest edge at rest."""
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    source = numpy_support.vtk_to_numpy(grid.GetPointData().GetArray("MGM_SourcePointId"))
    cells = grid.GetCells()
    offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = numpy_support.vtk_to_numpy(cells.GetConnectivityArray())
    ratios = []
    for c in range(grid.GetNumberOfCells()):
        ids = connectivity[offsets[c]:offsets[c + 1]]
        if (source[ids] < 0).any():
            continue
        now = max(numpy.linalg.norm(points[a] - points[b]) for i, a in enumerate(ids) for b in ids[i + 1:])
        rest = max(numpy.linalg.norm(rest_points[source[a]] - rest_points[source[b]])
                   for i, a in enumerate(ids) for b in ids[i + 1:])
        ratios.append(now / rest)
    return numpy.array(ratios)


def network_pieces(particles):
    """The connected pieces of a particle set's lines (the intact links): a label per
    particle."""
    n = particles.GetNumberOfPoints()
    parent = list(range(n))

    def root(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    if particles.GetNumberOfLines():
        for a, b in numpy_support.vtk_to_numpy(particles.GetLines().GetConnectivityArray()).reshape(-1, 2):
            parent[root(a)] = root(b)
    return numpy.unique([root(i) for i in range(n)], return_inverse=True)[1]
