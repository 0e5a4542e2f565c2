# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkMGMFlood (paper 4.1.1): every metric, graph and root mode against independent
computations: a plain Dijkstra written here over adjacency read from VTK's own cell API,
numpy distances, VTK's cell locator."""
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
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_POLYHEDRON, VTK_PYRAMID, VTK_QUAD, VTK_TETRA, VTK_VERTEX,
                                           VTK_WEDGE, vtkCellLocator, vtkPolyData)
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkCommonTransforms import vtkTransform

import mgm

CELL_TYPES = {"tetra": VTK_TETRA, "hexahedron": VTK_HEXAHEDRON, "wedge": VTK_WEDGE, "pyramid": VTK_PYRAMID,
              "polyhedron": VTK_POLYHEDRON}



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


def test_volume_nodes_of_a_mesh_with_surface_cells():
    """Cells that are not volumes are no nodes: their tuples of the cell arrays hold -1,
    the volumes' hold their K nearest particles (ids from ParticleId) by centroid distance."""
    grid = mesh_of(VTK_HEXAHEDRON)
    volumes = grid.GetNumberOfCells()
    grid.InsertNextCell(VTK_QUAD, 4, [0, 1, 6, 5])  # a face of the box, and a lone vertex
    grid.InsertNextCell(VTK_VERTEX, 1, [3])
    g = rng(3350)
    positions = g.uniform([0, 0, 0], [4, 2.4, 1.8], size=(5, 3))
    particles = particle_set(positions)
    particle_ids = numpy.array([40, 10, 30, 20, 50])
    particles.GetPointData().AddArray(numpy_support.numpy_to_vtkIdTypeArray(particle_ids, deep=1))
    particles.GetPointData().GetArray(0).SetName("ParticleId")
    f = flood(grid, particles, NodeDimension=3, MaximumNumberOfParticles=3, WeightParticleId=30)
    out = f.GetOutput()
    centroids = numpy.array([numpy.mean([grid.GetPoint(grid.GetCell(c).GetPointId(i)) for i in range(8)], axis=0)
                             for c in range(volumes)])
    fields = [numpy.linalg.norm(centroids - p, axis=1) for p in positions]
    indices, weights = k_best(fields, 3)
    ids = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_FloodIds"))
    got_weights = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_FloodWeights"))
    field = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_ParticleWeight"))
    assert ids.shape == (volumes + 2, 3) and field.shape == (volumes + 2,)
    numpy.testing.assert_array_equal(ids[:volumes], particle_ids[indices])
    numpy.testing.assert_allclose(got_weights[:volumes], weights, atol=1e-12)
    numpy.testing.assert_allclose(field[:volumes], fields[2], atol=1e-12)
    numpy.testing.assert_array_equal(ids[volumes:], -1)
    numpy.testing.assert_array_equal(got_weights[volumes:], -1.0)
    numpy.testing.assert_array_equal(field[volumes:], -1.0)
    # vertex nodes of the same mesh: every point is a node, the ids translated in place
    f = flood(grid, particles, MaximumNumberOfParticles=2)
    nodes = points_of(grid)
    indices, weights = k_best([numpy.linalg.norm(nodes - p, axis=1) for p in positions], 2)
    numpy.testing.assert_array_equal(point_array(f.GetOutput(), "MGM_FloodIds"), particle_ids[indices])
    numpy.testing.assert_allclose(point_array(f.GetOutput(), "MGM_FloodWeights"), weights, atol=1e-12)
    assert f.GetOutput().GetPointData().GetArray("MGM_ParticleWeight") is None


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


def test_roots_by_scan_and_by_locator_are_the_same():
    """The first search of a mesh for a few particles scans the nodes, the next ones and
    searches for many particles use a locator: the same roots (equally near vertices of the
    lattice first in x, y, z order), so the same floods."""
    grid = mesh_of(VTK_TETRA)
    g = rng(3370)
    nodes = points_of(grid)
    neighbours = vertex_edges(grid)
    # cube centres and face centres (8 and 4 equally near vertices), then random points
    x, y, z = (numpy.unique(nodes[:, a]) for a in range(3))
    mid = lambda values, i: (values[i] + values[i + 1]) / 2
    ties = numpy.array([[mid(x, 0), mid(y, 0), mid(z, 0)], [mid(x, 2), mid(y, 1), mid(z, 0)],
                        [x[1], mid(y, 0), mid(z, 1)], [mid(x, 3), y[2], mid(z, 0)]])
    few = numpy.vstack([ties, g.uniform(nodes.min(axis=0), nodes.max(axis=0), size=(4, 3))])
    many = numpy.vstack([few, g.uniform(nodes.min(axis=0), nodes.max(axis=0), size=(70, 3))])

    def by_lattice_order(p, k):
        d = numpy.linalg.norm(nodes - p, axis=1)
        return numpy.lexsort((nodes[:, 2], nodes[:, 1], nodes[:, 0], d))[:k]

    for positions in (few, many):
        fields = [dijkstra(neighbours, [(r, 0.0) for r in by_lattice_order(p, 3)], lambda a, b: 1.0)
                  for p in positions]
        ids, weights = k_best(fields, 2)
        f = mgm.vtkMGMFlood()
        f.SetInputData(0, grid)
        f.SetMetricToTopological()
        f.SetRootModeToNearestVertices()
        f.SetNumberOfRoots(3)
        f.SetMaximumNumberOfParticles(2)
        for first in (True, False):  # the first search (a scan for few), then the locator's
            if not first:
                f.SetInputData(1, particle_set(positions[::-1]))
                f.Update()
            f.SetInputData(1, particle_set(positions))
            f.Update()
            numpy.testing.assert_array_equal(point_array(f.GetOutput(), "MGM_FloodIds"), ids)
            numpy.testing.assert_array_equal(point_array(f.GetOutput(), "MGM_FloodWeights"), weights)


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


def test_the_same_result_on_one_and_two_threads(tmp_path):
    script = os.path.join(os.path.dirname(__file__), "..", "Support", "flood_to_npz.py")
    outputs = []
    for threads in ("1", "2"):
        out = tmp_path / ("flood_%s.npz" % threads)
        env = dict(os.environ, OMP_NUM_THREADS=threads)
        subprocess.run([sys.executable, script, str(out)], env=env, check=True)
        outputs.append(numpy.load(out))
    assert outputs[0].files == outputs[1].files and len(outputs[0].files) >= 6
    for name in outputs[0].files:
        numpy.testing.assert_array_equal(outputs[0][name], outputs[1][name], err_msg=name)


def test_bad_flood_input(beam):
    mesh = beam.GetOutput()
    positions = inside_beam(rng(3900), 4)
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


def test_the_graph_is_kept_while_the_mesh_is_unchanged():
    """Changing the particles, K, the roots or the cut-off floods again on the kept graph
    (GraphTime 0) with the output of a fresh flood; a new graph or a changed mesh rebuilds."""
    grid = mesh_of(VTK_TETRA, (6, 4, 3))
    g = rng(3300)
    mesh = producer(grid)
    source = producer(particle_set(g.uniform([0, 0, 0], [6, 3.2, 2.7], size=(7, 3))))
    kept = mgm.vtkMGMFlood()
    kept.SetInputConnection(mesh.GetOutputPort())
    kept.SetSourceConnection(source.GetOutputPort())
    kept.SetMetricToTopological()
    kept.Update()
    assert kept.GetGraphTime() > 0

    def same_as_fresh(settings):
        fresh = flood(grid, source.GetOutputDataObject(0), Metric=mgm.vtkMGMFlood.TOPOLOGICAL, **settings)
        for name in ("MGM_FloodIds", "MGM_FloodWeights"):
            numpy.testing.assert_array_equal(point_array(kept.GetOutput(), name), point_array(fresh.GetOutput(), name))

    changes = [("particles", {}), ("MaximumNumberOfParticles", {"MaximumNumberOfParticles": 3}),
               ("RootMode", {"MaximumNumberOfParticles": 3, "RootMode": mgm.vtkMGMFlood.NEAREST_VERTICES}),
               ("Cutoff", {"MaximumNumberOfParticles": 3, "RootMode": mgm.vtkMGMFlood.NEAREST_VERTICES, "Cutoff": 2.5})]
    for what, settings in changes:
        if what == "particles":
            source.SetOutput(particle_set(g.uniform([0, 0, 0], [6, 3.2, 2.7], size=(7, 3))))
        for name, value in settings.items():
            getattr(kept, "Set" + name)(value)
        kept.Update()
        assert kept.GetGraphTime() == 0, what + " rebuilt the graph"
        same_as_fresh(settings)
    settings = dict(changes[-1][1], ArcDimension=2)
    kept.SetArcDimension(2)
    kept.Update()
    assert kept.GetGraphTime() > 0, "another graph was not built"
    same_as_fresh(settings)
    # the mesh moved in place: points and graph again
    points = points_of(grid)
    grid.GetPoints().SetData(numpy_support.numpy_to_vtk(points * [1.0, 2.0, 0.5], deep=1))
    grid.Modified()
    kept.Update()
    assert kept.GetGraphTime() > 0, "a changed mesh kept the old graph"
    same_as_fresh(settings)
