# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkMGMFilter (paper 4.1.2): every filter mode, the influence coefficients and the
unreached nodes against independent computations (numpy distances and sorting, VTK's cell
locator)."""
import heapq
import os
import subprocess
import sys

import numpy
import pytest
from mgm_testing import Errors, inside_beam, particle_set, point_array, points_of, producer, read_mesh, rng
from meshes import cell_faces_neighbours, mesh_of, vertex_edges
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_POLYHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE,
                                           vtkCellLocator, vtkPolyData)
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkCommonTransforms import vtkTransform

import mgm

def selection(mesh, positions, k=8, metric="Geometric", influence=None, **settings):
    f = mgm.vtkMGMFlood()
    f.SetInputData(0, mesh)
    particles = particle_set(positions, influence)
    f.SetInputData(1, particles)
    getattr(f, "SetMetricTo" + metric)()
    f.SetMaximumNumberOfParticles(k)
    s = mgm.vtkMGMFilter()
    s.SetInputConnection(f.GetOutputPort())
    s.SetInputData(1, particles)
    for name, value in settings.items():
        if value is None:
            getattr(s, "Set" + name)()
        elif isinstance(value, tuple):
            getattr(s, "Set" + name)(*value)
        else:
            getattr(s, "Set" + name)(value)
    s.Update()
    return f, s


def test_interval_and_at_least_with_influence():
    grid = mesh_of(VTK_HEXAHEDRON)
    g = rng(3500)
    positions = g.uniform([0, 0, 0], [4, 2.4, 1.8], size=(12, 3))
    influence = g.uniform(0.5, 2.0, size=12)
    nodes = points_of(grid)
    scaled = numpy.linalg.norm(nodes[:, None] - positions[None], axis=2) * influence
    order = numpy.argsort(scaled, axis=1, kind="stable")
    for mode, keep in (
            ("Interval", lambda row, best: row - best <= 0.8),
            ("AtLeast", lambda row, best: (row - best <= 0.8) | (numpy.arange(row.size) < 5))):
        _, s = selection(grid, positions, k=12, influence=influence, **{"ModeTo" + mode: None},
                         Interval=(0.0, 0.8), Count=5)
        got = point_array(s.GetOutput(), "MGM_ParticleIds")
        for v in range(len(nodes)):
            row = scaled[v, order[v]]
            expected = order[v][keep(row, row[0])]
            kept = got[v][got[v] >= 0]
            numpy.testing.assert_array_equal(kept, expected, err_msg="%s, node %d" % (mode, v))


def test_non_planar_particles():
    grid = mesh_of(VTK_HEXAHEDRON)
    g = rng(3600)
    flat = numpy.column_stack([g.uniform(0, 4, 8), g.uniform(0, 2.4, 8), numpy.full(8, 0.9)])  # coplanar
    positions = numpy.vstack([flat, g.uniform([0, 0, 0], [4, 2.4, 1.8], size=(3, 3))])
    _, s = selection(grid, positions, k=11, ModeToNonPlanar=None)
    got = point_array(s.GetOutput(), "MGM_ParticleIds")
    nodes = points_of(grid)
    order = numpy.argsort(numpy.linalg.norm(nodes[:, None] - positions[None], axis=2), axis=1, kind="stable")
    for v in range(len(nodes)):
        picked = []  # the greedy rule, with numpy's floating-point determinants
        for j in order[v]:
            edges = [positions[i] - positions[picked[0]] for i in picked[1:]] + \
                [positions[j] - positions[picked[0]]] if picked else []
            if len(picked) == 0 or (len(picked) == 1 and numpy.any(edges[0] != 0)) or \
                    (len(picked) == 2 and numpy.linalg.norm(numpy.cross(*edges)) > 1e-9) or \
                    (len(picked) == 3 and abs(numpy.linalg.det(numpy.array(edges))) > 1e-9):
                picked.append(j)
            if len(picked) == 4:
                break
        assert sorted(got[v]) == sorted(picked), "node %d" % v
        assert any(j >= 8 for j in got[v]), "four coplanar particles were kept"


def test_inside_volume(beam):
    mesh = beam.GetOutput()
    g = rng(3700)
    positions = inside_beam(g, 30)
    _, s = selection(mesh, positions, k=30, ModeToInsideVolume=None)
    got = point_array(s.GetOutput(), "MGM_ParticleIds")
    locator = vtkCellLocator()
    locator.SetDataSet(mesh)
    locator.BuildLocator()
    expected = [set() for _ in range(mesh.GetNumberOfPoints())]
    for j, p in enumerate(positions):
        cell = mesh.GetCell(locator.FindCell(list(p)))
        for i in range(cell.GetNumberOfPoints()):
            expected[cell.GetPointId(i)].add(j)
    for v in range(mesh.GetNumberOfPoints()):
        assert set(got[v][got[v] >= 0]) == expected[v], "vertex %d" % v


def two_beams(beam):
    moved = vtkTransform()
    moved.Translate(0, 5, 0)
    shifted = vtkTransformFilter()
    shifted.SetTransform(moved)
    shifted.SetInputConnection(beam.GetOutputPort())
    both = vtkAppendFilter()
    both.AddInputConnection(beam.GetOutputPort())
    both.AddInputConnection(shifted.GetOutputPort())
    both.Update()
    return both.GetOutput()


def test_unreached_nodes_in_a_component_without_particles(beam):
    mesh = two_beams(beam)
    positions = inside_beam(rng(3800), 3)  # all in the first beam
    n = beam.GetOutput().GetNumberOfPoints()
    for unreached in ("Static", "NearestParticle", "Error"):
        f = mgm.vtkMGMFlood()
        f.SetInputData(0, mesh)
        f.SetInputData(1, particle_set(positions))
        f.SetMetricToTopological()
        s = mgm.vtkMGMFilter()
        s.SetInputConnection(f.GetOutputPort())
        getattr(s, "SetUnreachedTo" + unreached)()
        errors = Errors(f, s)
        warnings = []
        f.AddObserver("WarningEvent", lambda *_: warnings.append(1))
        s.Update()
        assert warnings, "the flood did not warn about the unreached component"
        if unreached == "Error":
            assert "node(s) have no particle" in errors.text(), errors.text()
            continue
        ids = point_array(s.GetOutput(), "MGM_ParticleIds").reshape(mesh.GetNumberOfPoints(), -1)[:, 0]
        assert (ids[:n] >= 0).all()
        if unreached == "Static":
            assert (ids[n:] == -1).all()
        else:
            far = points_of(mesh)[n:]
            numpy.testing.assert_array_equal(
                ids[n:], numpy.linalg.norm(far[:, None] - positions[None], axis=2).argmin(axis=1))


def test_zero_and_negative_influence_are_refused(beam):
    mesh = beam.GetOutput()
    positions = inside_beam(rng(3900), 4)
    # zero and negative coefficients
    for bad in (0.0, -2.0):
        _, s = selection(mesh, positions, influence=[1, 1, bad, 1])
        assert s.GetOutput().GetNumberOfPoints() == 0
    f, s = selection(mesh, positions, influence=[1, 1, 0.0, 1])
    errors = Errors(s)
    s.Modified()
    s.Update()
    assert "particle 2 has influence coefficient 0" in errors.text(), errors.text()
