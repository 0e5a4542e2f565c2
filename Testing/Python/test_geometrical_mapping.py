# SPDX-License-Identifier: GPL-3.0-or-later
"""Geometrical mapping (paper 4.1): every metric, graph, root mode and filter mode of
vtkMGMFlood / vtkMGMFilter against independent computations: a plain Dijkstra written
here over adjacency read from VTK's own cell API, numpy distances, VTK's cell locator."""
import heapq
import os
import subprocess
import sys

import numpy
import pytest
from conftest import Errors, inside_beam, point_array, points_of, read_mesh, rng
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

CELL_TYPES = {"tetra": VTK_TETRA, "hexahedron": VTK_HEXAHEDRON, "wedge": VTK_WEDGE, "pyramid": VTK_PYRAMID,
              "polyhedron": VTK_POLYHEDRON}


def particle_set(positions, influence=None):
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for p in positions:
        points.InsertNextPoint(*p)
    poly = vtkPolyData()
    poly.SetPoints(points)
    if influence is not None:
        array = vtkDoubleArray()
        array.SetName("Influence")
        for c in influence:
            array.InsertNextValue(c)
        poly.GetPointData().AddArray(array)
    return poly


def producer(data):
    p = vtkTrivialProducer()
    p.SetOutput(data)
    return p


def flood(mesh, particles, **settings):
    f = mgm.vtkMGMFlood()
    f.SetInputData(0, mesh)
    f.SetInputData(1, particles)
    for name, value in settings.items():
        getattr(f, "Set" + name)(value)
    f.Update()
    return f


def dijkstra(neighbours, roots, cost):
    """Plain Dijkstra: roots is [(node, weight)], cost(a, b) the arc's weight."""
    distance = [numpy.inf] * len(neighbours)
    queue = []
    for node, w in roots:
        if w < distance[node]:
            distance[node] = w
            heapq.heappush(queue, (w, node))
    while queue:
        w, a = heapq.heappop(queue)
        if w > distance[a]:
            continue
        for b in neighbours[a]:
            nw = w + cost(a, b)
            if nw < distance[b]:
                distance[b] = nw
                heapq.heappush(queue, (nw, b))
    return numpy.array(distance)


def k_best(fields, k):
    """Ids and weights of the k best particles per node from full fields[p][node]."""
    fields = numpy.array(fields).T  # node x particle
    order = numpy.lexsort((numpy.broadcast_to(numpy.arange(fields.shape[1]), fields.shape), fields), axis=1)[:, :k]
    weights = numpy.take_along_axis(fields, order, axis=1)
    ids = numpy.where(numpy.isfinite(weights), order, -1)
    return ids, numpy.where(numpy.isfinite(weights), weights, -1.0)


def nearest_nodes(nodes, x, k=1):
    return numpy.argsort(numpy.linalg.norm(nodes - x, axis=1), kind="stable")[:k]


@pytest.mark.parametrize("name", sorted(CELL_TYPES))
def test_topological_flood_on_every_cell_type(name):
    grid = mesh_of(CELL_TYPES[name])
    g = rng(3100 + CELL_TYPES[name])
    positions = g.uniform([0, 0, 0], [4, 2.4, 1.8], size=(6, 3))
    f = flood(grid, particle_set(positions), MaximumNumberOfParticles=4, Metric=mgm.vtkMGMFlood.TOPOLOGICAL)
    nodes = points_of(grid)
    neighbours = vertex_edges(grid)
    fields = [dijkstra(neighbours, [(nearest_nodes(nodes, p)[0], 0.0)], lambda a, b: 1.0) for p in positions]
    ids, weights = k_best(fields, 4)
    out = f.GetOutput()
    numpy.testing.assert_array_equal(point_array(out, "MGM_FloodIds"), ids)
    numpy.testing.assert_array_equal(point_array(out, "MGM_FloodWeights"), weights)


def test_hybrid_flood_uses_edge_lengths_and_node_weights():
    grid = mesh_of(VTK_TETRA)
    g = rng(3200)
    positions = g.uniform([0, 0, 0], [4, 2.4, 1.8], size=(5, 3))
    node_weight = vtkDoubleArray()
    node_weight.SetName("Stiffness")
    values = g.uniform(0.0, 0.3, size=grid.GetNumberOfPoints())
    for v in values:
        node_weight.InsertNextValue(v)
    grid.GetPointData().AddArray(node_weight)
    f = mgm.vtkMGMFlood()
    f.SetInputData(0, grid)
    f.SetInputData(1, particle_set(positions))
    f.SetMetricToHybrid()
    f.SetNodeWeightArrayName("Stiffness")
    f.SetMaximumNumberOfParticles(3)
    f.Update()
    nodes = points_of(grid)
    neighbours = vertex_edges(grid)
    fields = []
    for p in positions:
        root = nearest_nodes(nodes, p)[0]
        fields.append(dijkstra(neighbours, [(root, numpy.linalg.norm(nodes[root] - p))],
                               lambda a, b: numpy.linalg.norm(nodes[a] - nodes[b]) + values[b]))
    ids, weights = k_best(fields, 3)
    numpy.testing.assert_array_equal(point_array(f.GetOutput(), "MGM_FloodIds"), ids)
    numpy.testing.assert_allclose(point_array(f.GetOutput(), "MGM_FloodWeights"), weights, atol=1e-12)


def test_volume_nodes_through_faces_and_a_cell_array():
    grid = mesh_of(VTK_HEXAHEDRON)
    g = rng(3300)
    positions = g.uniform([0, 0, 0], [4, 2.4, 1.8], size=(4, 3))
    volume = vtkDoubleArray()
    volume.SetName("Volume")
    cell_values = g.uniform(0.5, 1.5, size=grid.GetNumberOfCells())
    for v in cell_values:
        volume.InsertNextValue(v)
    grid.GetCellData().AddArray(volume)
    f = mgm.vtkMGMFlood()
    f.SetInputData(0, grid)
    f.SetInputData(1, particle_set(positions))
    f.SetMetricToHybrid()
    f.SetNodeDimension(3)
    f.SetArcDimension(2)
    f.SetArcWeightArrayName("Volume")
    f.SetRootModeToEnclosingCell()
    f.SetMaximumNumberOfParticles(2)
    f.Update()
    out = f.GetOutput()
    assert out.GetPointData().GetArray("MGM_FloodIds") is None
    neighbours = cell_faces_neighbours(grid)
    centroids = numpy.array([numpy.mean([grid.GetPoint(grid.GetCell(c).GetPointId(i)) for i in range(8)], axis=0)
                             for c in range(grid.GetNumberOfCells())])
    locator = vtkCellLocator()
    locator.SetDataSet(grid)
    locator.BuildLocator()
    fields = []
    for p in positions:
        cell = locator.FindCell(list(p))
        assert cell >= 0
        fields.append(dijkstra(neighbours, [(cell, numpy.linalg.norm(centroids[cell] - p))],
                               lambda a, b: 0.5 * (cell_values[a] + cell_values[b])))
    ids, weights = k_best(fields, 2)
    cell_ids = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_FloodIds"))
    numpy.testing.assert_array_equal(cell_ids, ids)
    numpy.testing.assert_allclose(numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_FloodWeights")),
                                  weights, atol=1e-12)


def test_root_modes():
    grid = mesh_of(VTK_TETRA)
    positions = numpy.array([[1.3, 1.1, 0.7], [3.2, 0.5, 1.1]])
    nodes = points_of(grid)
    neighbours = vertex_edges(grid)
    locator = vtkCellLocator()
    locator.SetDataSet(grid)
    locator.BuildLocator()
    for mode, roots_of in (
            ("NearestVertices", lambda p: nearest_nodes(nodes, p, 3)),
            ("EnclosingCell", lambda p: [grid.GetCell(locator.FindCell(list(p))).GetPointId(i) for i in range(4)])):
        f = mgm.vtkMGMFlood()
        f.SetInputData(0, grid)
        f.SetInputData(1, particle_set(positions))
        f.SetMetricToTopological()
        getattr(f, "SetRootModeTo" + mode)()
        f.SetNumberOfRoots(3)
        f.SetMaximumNumberOfParticles(2)
        f.Update()
        fields = [dijkstra(neighbours, [(r, 0.0) for r in roots_of(p)], lambda a, b: 1.0) for p in positions]
        ids, weights = k_best(fields, 2)
        numpy.testing.assert_array_equal(point_array(f.GetOutput(), "MGM_FloodIds"), ids, err_msg=mode)
        numpy.testing.assert_array_equal(point_array(f.GetOutput(), "MGM_FloodWeights"), weights, err_msg=mode)


def test_cutoff_and_the_weight_field_of_one_particle(beam):
    g = rng(3400)
    positions = inside_beam(g, 4)
    f = mgm.vtkMGMFlood()
    f.SetInputConnection(beam.GetOutputPort())
    f.SetInputData(1, particle_set(positions))
    f.SetMetricToTopological()
    f.SetMaximumNumberOfParticles(4)
    f.SetCutoff(3.0)
    f.SetWeightParticleId(2)
    errors = Errors(f)
    f.Update()
    weights = point_array(f.GetOutput(), "MGM_FloodWeights")
    assert weights.max() <= 3.0
    mesh = beam.GetOutput()
    nodes = points_of(mesh)
    field = dijkstra(vertex_edges(mesh), [(nearest_nodes(nodes, positions[2])[0], 0.0)], lambda a, b: 1.0)
    numpy.testing.assert_array_equal(point_array(f.GetOutput(), "MGM_ParticleWeight"), field)  # not cut off
    assert not errors.messages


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


def test_the_same_result_on_one_and_two_threads(tmp_path):
    script = os.path.join(os.path.dirname(__file__), "flood_to_npz.py")
    outputs = []
    for threads in ("1", "2"):
        out = tmp_path / ("flood_%s.npz" % threads)
        env = dict(os.environ, OMP_NUM_THREADS=threads)
        subprocess.run([sys.executable, script, str(out)], env=env, check=True)
        outputs.append(numpy.load(out))
    assert outputs[0].files == outputs[1].files and len(outputs[0].files) >= 6
    for name in outputs[0].files:
        numpy.testing.assert_array_equal(outputs[0][name], outputs[1][name], err_msg=name)


def test_bad_input_messages(beam, tmp_path):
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
    # K = 0: a warning, and K = 1 is used
    f = mgm.vtkMGMFlood()
    warnings = []
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING

    @calldata_type(VTK_STRING)
    def on_warning(_o, _e, message):
        warnings.append(message)

    f.AddObserver("WarningEvent", on_warning)
    f.SetMaximumNumberOfParticles(0)
    assert f.GetMaximumNumberOfParticles() == 1 and "below 1" in "".join(warnings)
    # a particle far outside the mesh, with enclosing-cell roots: named in a warning
    warnings.clear()
    f.SetInputData(0, mesh)
    f.SetInputData(1, particle_set(numpy.vstack([positions, [[100.0, 50.0, 0.0]]])))
    f.SetMetricToTopological()
    f.SetRootModeToEnclosingCell()
    f.Update()
    assert "lie in no volume" in "".join(warnings) and "(4)" in "".join(warnings), warnings
    assert f.GetOutput().GetNumberOfPoints() == mesh.GetNumberOfPoints()
    # NaN coordinates in the mesh
    bad = mesh.NewInstance()
    bad.DeepCopy(mesh)
    bad.GetPoints().SetPoint(7, float("nan"), 0, 0)
    f = mgm.vtkMGMFlood()
    f.SetInputData(0, bad)
    f.SetInputData(1, particle_set(positions))
    errors = Errors(f)
    f.Update()
    assert "mesh point 7 has a non-finite position" in errors.text(), errors.text()
    # an unknown graph
    f = mgm.vtkMGMFlood()
    f.SetInputData(0, mesh)
    f.SetInputData(1, particle_set(positions))
    f.SetMetricToTopological()
    f.SetNodeDimension(3)
    f.SetArcDimension(3)
    errors = Errors(f)
    f.Update()
    assert "not a graph of the paper" in errors.text(), errors.text()
