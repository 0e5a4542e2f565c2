# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkMGMTear (paper 4.3): the mesh tears where the motion says so, and stays torn.

Checked against independent computations: cell volumes from the faces (numpy), VTK's
vtkConnectivityFilter for the fragments, the crack faces of the fragment surfaces for
the duplicated points, the rest shape for the copies; scrubbing, parameters and thread
counts for the state over time; the bad inputs of issue 5.
"""
import os
import subprocess
import sys

import numpy
import pytest
from mgm_testing import Chain, Errors, Motion, at, point_array, points_of, producer, read_mesh, rng, tear_of
from meshes import mesh_of
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_POLYHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE)
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline, vtkTrivialProducer
from vtkmodules.vtkFiltersCore import vtkAppendFilter, vtkConnectivityFilter

import mgm



def cell_faces(grid, c):
    if grid.GetCellType(c) == VTK_POLYHEDRON:
        ids = vtkIdList()
        grid.GetFaceStream(c, ids)
        stream, faces, k = [ids.GetId(i) for i in range(ids.GetNumberOfIds())], [], 1
        for _ in range(stream[0]):
            faces.append(stream[k + 1:k + 1 + stream[k]])
            k += 1 + stream[k]
        return faces
    cell = grid.GetCell(c)
    return [[cell.GetFace(f).GetPointId(i) for i in range(cell.GetFace(f).GetNumberOfPoints())]
            for f in range(cell.GetNumberOfFaces())]


def cell_volumes(grid, points):
    """Divergence theorem over each cell's faces (fanned): independent of VTK's quadrature."""
    volumes = []
    for c in range(grid.GetNumberOfCells()):
        total = 0.0
        for face in cell_faces(grid, c):
            p = points[face]
            for i in range(1, len(face) - 1):
                total += numpy.dot(p[0], numpy.cross(p[i], p[i + 1])) / 6.0
        volumes.append(total)
    return numpy.array(volumes)


def rest_points(out):
    return points_of(out) - point_array(out, "MGM_Displacement")


def connectivity_labels(grid):
    f = vtkConnectivityFilter()
    f.SetInputData(grid)
    f.SetExtractionModeToAllRegions()
    f.ColorRegionsOn()
    f.Update()
    return numpy_support.vtk_to_numpy(f.GetOutput().GetCellData().GetArray("RegionId")), f.GetNumberOfExtractedRegions()


def same_partition(a, b):
    pairs = set(zip(a.tolist(), b.tolist()))
    return len(pairs) == len(set(a.tolist())) == len(set(b.tolist()))


def pinned_points(grid):
    """Points whose cells are not all joined through faces that hold the point: pieces
    pinned together at a point or along an edge (faces compared as point sets)."""
    faces = [[frozenset(f) for f in cell_faces(grid, c)] for c in range(grid.GetNumberOfCells())]
    star, cells_of_face = {}, {}
    for c, fs in enumerate(faces):
        for f in fs:
            cells_of_face.setdefault(f, []).append(c)
            for p in f:
                star.setdefault(p, set()).add(c)
    pinned = []
    for p, cells in star.items():
        first = min(cells)
        reached, todo = {first}, [first]
        while todo:
            c = todo.pop()
            for f in faces[c]:
                if p in f:
                    for d in cells_of_face[f]:
                        if d not in reached:
                            reached.add(d)
                            todo.append(d)
        if reached != cells:
            pinned.append(p)
    return pinned


def check_torn_mesh(mesh, out, surface):
    """The correctness properties of issue 5 on one output."""
    rest_in = points_of(mesh)
    rest_out = rest_points(out)
    v_in = numpy.abs(cell_volumes(mesh, rest_in)).sum()
    v_out = cell_volumes(out, rest_out)
    assert abs(numpy.abs(v_out).sum() - v_in) <= 1e-12 * v_in, "the volume changed"
    assert (numpy.abs(v_out) > 1e-9 * v_in / len(v_out)).all(), "a cell of zero volume"
    used = numpy.zeros(out.GetNumberOfPoints(), bool)
    for c in range(out.GetNumberOfCells()):
        ids = vtkIdList()
        out.GetCellPoints(c, ids)
        used[[ids.GetId(i) for i in range(ids.GetNumberOfIds())]] = True
    assert used.all(), "%d points used by no cell" % (~used).sum()
    pinned = pinned_points(out)
    assert not pinned, "cells meet at points %s without a face between them" % pinned[:5]
    fragments = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_Fragment"))
    labels, count = connectivity_labels(out)
    assert count == fragments.max() + 1 and same_partition(fragments, labels)
    source = point_array(out, "MGM_SourcePointId")
    copies = source >= 0
    numpy.testing.assert_allclose(rest_out[copies], rest_in[source[copies]], rtol=0, atol=1e-12)
    crack = numpy_support.vtk_to_numpy(surface.GetCellData().GetArray("MGM_CrackFace"))
    return fragments, source, crack


def pull_apart_beam(spacing=1.0, **settings):
    beam = read_mesh("beam.vtu")
    s = mgm.vtkMGMMassInteractionSource()
    s.SetScenarioToPullApart()
    s.SetLatticeSpacing(spacing)
    chain = Chain(beam, s, k=4)
    return beam, s, chain, tear_of(chain, s, **settings)


def test_the_beam_tears_in_two_where_links_break():
    beam, s, chain, tear = pull_apart_beam(ParticleEvents=False)
    out, surface = at(tear, mgm.time_steps(s)[-1])
    fragments, source, crack = check_torn_mesh(beam.GetOutput(), out, surface)
    events = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")).reshape(-1, 11)
    assert (events[:, 1] == 4).all(), "broken links only"
    # two halves, cut in the middle where the links broke (pieces of a few cells split
    # between an early partial crack and the final cut may stand apart)
    rest = rest_points(out)
    centre = numpy.array([rest[[out.GetCell(c).GetPointId(i) for i in range(out.GetCell(c).GetNumberOfPoints())]]
                          .mean(axis=0)[0] for c in range(out.GetNumberOfCells())])
    sizes = numpy.bincount(fragments)
    left, right = numpy.argsort(sizes)[::-1][:2]
    assert sizes[left] + sizes[right] >= 0.98 * len(fragments)
    assert len(set(fragments[centre < 5.0])) == 1 and len(set(fragments[centre > 6.0])) == 1
    assert fragments[centre < 5.0][0] != fragments[centre > 6.0][0]
    added = out.GetNumberOfPoints() - beam.GetOutput().GetNumberOfPoints()
    assert events[:, 9].sum() + events[:, 10].sum() == added, "the log counts every point added"
    assert crack.sum() > 0
    # each half moves by its own particles
    particles = point_array(out, "MGM_ParticleIds")
    sides = {left: set(), right: set()}
    for c in numpy.where((fragments == left) | (fragments == right))[0]:
        cell = vtkIdList()
        out.GetCellPoints(int(c), cell)
        for i in range(cell.GetNumberOfIds()):
            sides[fragments[c]].update(particles[cell.GetId(i)][particles[cell.GetId(i)] >= 0].tolist())
    assert not sides[left] & sides[right]


@pytest.mark.parametrize("cell_type", [VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID, VTK_POLYHEDRON])
def test_every_cell_type_tears_between_two_particles(cell_type):
    grid = mesh_of(cell_type, (6, 3, 3))
    mesh = producer(grid)
    # two particles a little off the box's axis, pulled apart along x
    rest = numpy.array([[0.7, 1.1, 1.3], [5.3, 1.3, 1.4]])
    times = [0.0, 1.0, 2.0]
    positions = [rest + numpy.array([[-d, 0, 0], [d, 0, 0]]) for d in (0.0, 0.5, 3.0)]
    motion = Motion(times, positions)
    chain = Chain(mesh, motion, k=2)
    tear = tear_of(chain, motion, ElongationThreshold=1.5)
    out, surface = at(tear, 2.0)
    fragments, source, _ = check_torn_mesh(grid, out, surface)
    assert fragments.max() == 1
    frontier = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents"))[:, 7]
    assert list(frontier) == [2], "one tear, between points (Figure 4.2)"
    x = points_of(out)[:, 0]
    left = numpy.unique(numpy.concatenate([[out.GetCell(c).GetPointId(i) for i in range(out.GetCell(c).GetNumberOfPoints())]
                                           for c in range(out.GetNumberOfCells()) if fragments[c] == 0]))
    assert x[left].max() < x[numpy.setdiff1d(numpy.arange(len(x)), left)].min(), "the halves moved apart"


def test_scrubbing_gives_the_same_frames_and_parameters_recompute():
    _, s, _, tear = pull_apart_beam(spacing=1.0, BrokenLinkEvents=False, ElongationThreshold=1.2)
    steps = mgm.time_steps(s)
    middle, last = steps[20], steps[-1]  # the first tears come at 0.4, more at 0.42

    def snapshot(time):
        out, surface = at(tear, time)
        cells = numpy_support.vtk_to_numpy(out.GetCells().GetConnectivityArray()).copy()
        return points_of(out).copy(), cells, out.GetFieldData().GetArray("MGM_TearEvents").GetNumberOfTuples()

    first_last, first_middle = snapshot(last), snapshot(middle)
    assert first_last[2] > first_middle[2] > 0, "tears accumulate"
    for again in (snapshot(last), snapshot(middle), snapshot(last)):
        reference = first_last if again[2] == first_last[2] else first_middle
        for a, b in zip(again[:2], reference[:2]):
            numpy.testing.assert_array_equal(a, b)
    tear.SetElongationThreshold(1.5)
    other = snapshot(last)[0]
    assert other.shape != first_last[0].shape or not numpy.array_equal(other, first_last[0]), \
        "a parameter change recomputes"
    tear.SetElongationThreshold(1.2)
    for a, b in zip(snapshot(last)[:2], first_last[:2]):
        numpy.testing.assert_array_equal(a, b)


def test_going_back_in_time_starts_from_a_nearby_step():
    """Scrubbing back starts again from a kept step near the one asked (at most 16 kept),
    not from the first, and gives what a filter that never went back gives."""
    grid = mesh_of(VTK_TETRA, (8, 3, 3))
    lo, hi = numpy.array(grid.GetBounds()[0::2]), numpy.array(grid.GetBounds()[1::2])
    rest = numpy.array([lo + (hi - lo) * (numpy.array([i, j, k]) + 0.5) / [4, 2, 2]
                        for k in range(2) for j in range(2) for i in range(4)])
    right = rest[:, 0] > (lo[0] + hi[0]) / 2
    times = numpy.linspace(0.0, 4.0, 41)
    motion = Motion(times, [rest + numpy.outer(right, [1.5 * t, 0.3 * numpy.sin(t), 0]) for t in times])
    asked = []
    answer = motion.RequestData
    motion.RequestData = lambda request, inInfo, outInfo: (asked.append(
        outInfo.GetInformationObject(0).Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP())),
        answer(request, inInfo, outInfo))[1]
    chain = Chain(producer(grid), motion, k=4, count=4, method="ShapeMatching")
    tear = tear_of(chain, motion, ElongationThreshold=1.2, MaximumTearsPerStep=2)

    def snapshot(filter, time):
        out, _ = at(filter, time)
        return (points_of(out).copy(), numpy_support.vtk_to_numpy(out.GetCells().GetConnectivityArray()).copy(),
                numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")).copy())

    snapshot(tear, times[-1])
    for k in (35, 29, 17, 3):
        asked.clear()
        again = snapshot(tear, times[k])
        assert min(asked) >= times[k] - 3 * (times[1] - times[0]) - 1e-12, "step %d started from %g" % (k, min(asked))
        fresh = snapshot(tear_of(chain, motion, ElongationThreshold=1.2, MaximumTearsPerStep=2), times[k])
        assert len(again[2]) > 0 or k < 10
        for a, b in zip(again, fresh):
            numpy.testing.assert_array_equal(a, b)


def test_three_thresholds_give_three_animations():
    counts = []
    for threshold in (1.05, 1.1, 1.3):
        _, s, _, tear = pull_apart_beam(BrokenLinkEvents=False, ElongationThreshold=threshold)
        out, _ = at(tear, mgm.time_steps(s)[-1])
        counts.append(out.GetPoints().GetNumberOfPoints())
    assert counts[0] > counts[1] > counts[2]


def test_the_same_output_on_one_and_two_threads(tmp_path):
    script = os.path.join(os.path.dirname(__file__), "..", "Support", "tear_to_npz.py")
    outputs = []
    for threads in ("1", "2"):
        out = tmp_path / ("tear_%s.npz" % threads)
        subprocess.run([sys.executable, script, str(out)], env=dict(os.environ, OMP_NUM_THREADS=threads),
                       check=True)
        outputs.append(numpy.load(out))
    assert outputs[0]["events"].shape[0] > 0
    for name in outputs[0].files:
        numpy.testing.assert_array_equal(outputs[0][name], outputs[1][name], err_msg=name)


def two_groups(grid, spread):
    """Particles on a 2 x 2 x 2 lattice in the box, the x > middle half moved by spread(t)."""
    lo, hi = numpy.array(grid.GetBounds()[0::2]), numpy.array(grid.GetBounds()[1::2])
    rest = numpy.array([lo + (hi - lo) * (numpy.array([i, j, k]) + 0.5) / 2
                        for k in range(2) for j in range(2) for i in range(2)])
    times = [0.0, 1.0, 2.0]
    moved = [rest + numpy.outer(rest[:, 0] > (lo[0] + hi[0]) / 2, [spread(t), 0, 0]) for t in times]
    return Motion(times, moved)


def test_thresholds_that_tear_everything_at_once_hold_the_limit():
    grid = mesh_of(VTK_TETRA, (4, 4, 4))
    mesh = producer(grid)
    motion = two_groups(grid, lambda t: 2.0 * t)
    chain = Chain(mesh, motion, k=2)
    tear = tear_of(chain, motion, ElongationThreshold=1.01, MaximumTearsPerStep=3)  # every pair
    warnings = []
    tear.AddObserver("WarningEvent", lambda *_: warnings.append(1))
    out, surface = at(tear, 1.0)
    events = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")).reshape(-1, 11)
    assert len(events) == 3 and warnings
    check_torn_mesh(grid, out, surface)


def test_a_broken_link_across_a_third_particle_grows_the_areas_until_they_meet():
    """Figure 5.2: the link between the end particles breaks, the middle particle's area
    lies between theirs; the two areas grow through it until they meet and the box is cut
    there (logged as remapped); the middle particle keeps the side its centre is on."""
    grid = mesh_of(VTK_HEXAHEDRON, (6, 2, 2))
    mesh = producer(grid)
    rest = numpy.array([[0.5, 1.0, 1.0], [5.5, 1.0, 1.0], [3.2, 1.0, 1.0]])
    moved = rest + [[-1.0, 0, 0], [1.0, 0, 0], [0.0, 0, 0]]
    motion = Motion([0.0, 1.0], [rest, moved], broken_links=[(0, 1, 1.0)])
    chain = Chain(mesh, motion, k=1)
    out, surface = at(tear_of(chain, motion, ParticleEvents=False), 1.0)
    fragments, _, _ = check_torn_mesh(grid, out, surface)
    events = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")).reshape(-1, 11)
    assert len(events) == 1 and events[0, 7] == 3, "one event, remapped"
    assert fragments.max() == 1, "two pieces"
    particles = point_array(out, "MGM_ParticleIds").reshape(out.GetNumberOfPoints(), -1)[:, 0]
    pieces = {}
    for c in range(out.GetNumberOfCells()):
        ids = vtkIdList()
        out.GetCellPoints(c, ids)
        pieces.setdefault(fragments[c], set()).update(particles[[ids.GetId(i) for i in range(ids.GetNumberOfIds())]].tolist())
    assert sorted(map(sorted, pieces.values())) in ([[0], [1, 2]], [[0, 2], [1]]), pieces


def test_an_event_on_particles_that_drive_no_cell():
    grid = mesh_of(VTK_HEXAHEDRON, (4, 3, 2))
    mesh = producer(grid)
    rest = numpy.array([[1.0, 1.0, 0.9], [3.0, 1.0, 0.9], [50.0, 50.0, 50.0]])  # the third is far away
    motion = Motion([0.0, 1.0], [rest, rest], broken_links=[(0, 2, 1.0)])
    chain = Chain(mesh, motion, k=1)
    tear = tear_of(chain, motion)
    messages = []
    tear.AddObserver("WarningEvent", lambda *_: messages.append(1))
    out, _ = at(tear, 1.0)
    assert messages, "a warning names the particles"
    events = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")).reshape(-1, 11)
    assert len(events) == 1 and events[0, 7] == 0, "logged as 'no cells'"
    assert out.GetNumberOfPoints() == grid.GetNumberOfPoints() and out.GetNumberOfCells() == grid.GetNumberOfCells()


def test_a_mesh_already_in_pieces():
    a, b = mesh_of(VTK_TETRA, (4, 2, 2)), mesh_of(VTK_TETRA, (4, 2, 2))
    append = vtkAppendFilter()
    append.AddInputData(a)
    shifted = vtkTrivialProducer()
    from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
    from vtkmodules.vtkCommonTransforms import vtkTransform
    move = vtkTransform()
    move.Translate(0, 5, 0)
    t = vtkTransformFilter()
    t.SetInputData(b)
    t.SetTransform(move)
    t.Update()
    append.AddInputData(t.GetOutput())
    append.Update()
    grid = append.GetOutput()
    mesh = producer(grid)
    rest = numpy.array([[0.5, 0.8, 0.9], [3.5, 0.8, 0.9], [2.0, 5.8, 0.9]])
    motion = Motion([0.0, 1.0], [rest, rest + [[-2, 0, 0], [2, 0, 0], [0, 0, 0]]])
    chain = Chain(mesh, motion, k=1)
    out, surface = at(tear_of(chain, motion), 1.0)
    fragments, _, _ = check_torn_mesh(grid, out, surface)
    assert fragments.max() + 1 == 3


def test_a_pair_compressed_to_zero_length():
    grid = mesh_of(VTK_TETRA, (4, 2, 2))
    mesh = producer(grid)
    rest = numpy.array([[0.8, 0.8, 0.9], [3.2, 0.8, 0.9]])
    motion = Motion([0.0, 1.0, 2.0], [rest, rest + [[0.6, 0, 0], [-0.6, 0, 0]], numpy.full((2, 3), 2.0)])
    chain = Chain(mesh, motion, k=1)
    out, surface = at(tear_of(chain, motion, CompressionThreshold=0.1), 2.0)
    events = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")).reshape(-1, 11)
    assert len(events) == 1 and events[0, 1] == 1 and events[0, 6] == 0.0, "compression, ratio 0"
    assert numpy.isfinite(points_of(out)).all()
    check_torn_mesh(grid, out, surface)


def test_an_inner_frontier_leaves_an_inner_crack():
    grid = mesh_of(VTK_TETRA, (9, 9, 9))
    mesh = producer(grid)
    lo, hi = numpy.array(grid.GetBounds()[0::2]), numpy.array(grid.GetBounds()[1::2])
    rest = numpy.array([lo + (hi - lo) * (numpy.array([i, j, k]) + 0.5) / 3 + [0.05, 0.03, 0.02]
                        for k in range(3) for j in range(3) for i in range(3)])
    moved = rest.copy()
    moved[13, 0] -= 1.0  # the centre and its +x neighbour move apart
    moved[14, 0] += 1.0
    motion = Motion([0.0, 1.0], [rest, moved])
    chain = Chain(mesh, motion, k=1)
    out, surface = at(tear_of(chain, motion, ElongationThreshold=1.3), 1.0)
    fragments, _, crack = check_torn_mesh(grid, out, surface)
    assert fragments.max() == 0, "one piece"
    assert crack.sum() > 0, "crack faces inside the volume"


def test_the_input_must_be_a_motion_map_output():
    grid = mesh_of(VTK_TETRA, (2, 2, 2))
    motion = Motion([0.0], [numpy.zeros((1, 3))])
    mesh = producer(grid)  # the ports do not keep their algorithms alive
    tear = mgm.vtkMGMTear()
    tear.SetInputConnection(mesh.GetOutputPort())
    tear.SetSourceConnection(motion.GetOutputPort())
    errors = Errors(tear)
    tear.Update()
    assert "MGM Motion Map" in errors.text() and tear.GetOutput().GetNumberOfCells() == 0


def test_edge_events_tear_where_the_mesh_stretches():
    grid = mesh_of(VTK_TETRA, (6, 3, 3))
    mesh = producer(grid)
    rest = numpy.array([[0.7, 1.1, 1.3], [5.3, 1.3, 1.4]])
    motion = Motion([0.0, 1.0, 2.0], [rest + [[-d, 0, 0], [d, 0, 0]] for d in (0.0, 0.5, 3.0)])
    chain = Chain(mesh, motion, k=2, method="WeightedMean")
    out, surface = at(tear_of(chain, motion, ParticleEvents=False, EdgeEvents=True, ElongationThreshold=1.5), 2.0)
    events = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")).reshape(-1, 11)
    assert len(events) >= 1 and (events[:, 1] == 2).all(), "edge elongation events"
    fragments, _, _ = check_torn_mesh(grid, out, surface)
    assert fragments.max() == 1


@pytest.mark.parametrize("method", ["WeightedMean", "RBF", "ShapeMatching", "Previous"])
def test_the_motion_map_function_carries_over(method):
    """Points the tears left alone are where the motion map put them; the torn halves
    follow their own particles with the same method (and the previous-frame reference)."""
    grid = mesh_of(VTK_TETRA, (8, 3, 3))
    mesh = producer(grid)
    lo, hi = numpy.array(grid.GetBounds()[0::2]), numpy.array(grid.GetBounds()[1::2])
    rest = numpy.array([lo + (hi - lo) * (numpy.array([i, j, k]) + 0.5) / [4, 2, 2] + [0.03, 0.02, 0.01]
                        for k in range(2) for j in range(2) for i in range(4)])
    right = rest[:, 0] > (lo[0] + hi[0]) / 2
    times = [0.0, 1.0, 2.0, 3.0]
    motion = Motion(times, [rest + numpy.outer(right, [1.5 * t, 0.2 * t, 0]) for t in times])
    chain = Chain(mesh, motion, k=4, count=4, method="Mean" if method == "Previous" else method)
    if method == "Previous":
        chain.motion.SetReferenceToPrevious()
    tear = tear_of(chain, motion, ElongationThreshold=1.3)
    out, surface = at(tear, 3.0)
    fragments, source, _ = check_torn_mesh(grid, out, surface)
    assert fragments.max() >= 1
    mapped = points_of(chain.motion.GetOutput())
    ids_in = point_array(chain.motion.GetOutput(), "MGM_ParticleIds")
    ids_out = point_array(out, "MGM_ParticleIds")
    moved = points_of(out)
    same = [v for v in range(out.GetNumberOfPoints()) if source[v] >= 0 and (ids_out[v] == ids_in[source[v]]).all()]
    assert len(same) > grid.GetNumberOfPoints() // 2
    numpy.testing.assert_allclose(moved[same], mapped[source[same]], rtol=0, atol=1e-9)
    # every point of the right half moved with the right particles only
    x = rest_points(out)[:, 0]
    right_points = x > (lo[0] + hi[0]) / 2 + 0.6
    assert numpy.isin(ids_out[right_points][ids_out[right_points] >= 0], numpy.where(right)[0]).all()
    # scrubbing back and forth gives the same frame
    again, _ = at(tear, 1.0)
    again, _ = at(tear, 3.0)
    numpy.testing.assert_array_equal(points_of(again), moved)


def random_scene(seed):
    """A box of one cell type, particles anywhere in it flying apart along random straight
    lines with noise, random broken links, thresholds, K, method and limit."""
    g = rng(seed)
    cell_type = [VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID, VTK_POLYHEDRON][g.integers(0, 5)]
    grid = mesh_of(cell_type, tuple(int(n) for n in g.integers(2, 7, size=3)))
    lo, hi = numpy.array(grid.GetBounds()[0::2]), numpy.array(grid.GetBounds()[1::2])
    count = int(g.integers(2, 40))
    rest = g.uniform(lo, hi, size=(count, 3))
    times = numpy.linspace(0.0, 1.0, int(g.integers(2, 7)))
    size = (hi - lo).max()
    velocity = g.normal(size=(count, 3)) * size * g.uniform(0.05, 0.6)
    frames = [rest + velocity * t ** 2 + (g.normal(size=(count, 3)) * 0.02 * size if t > 0 else 0) for t in times]
    links = [(*g.integers(0, count, 2), float(g.choice(times))) for _ in range(int(g.integers(1, 10)))] \
        if g.random() < 0.5 else []
    motion = Motion(times, frames, broken_links=links)
    chain = Chain(producer(grid), motion, k=int(g.integers(1, 6)), method=str(g.choice(["Mean", "WeightedMean"])))
    tear = tear_of(chain, motion, ElongationThreshold=float(g.uniform(1.01, 2.0)),
                   CompressionThreshold=float(g.choice([0.0, g.uniform(0.1, 0.9)])),
                   EdgeEvents=bool(g.random() < 0.3), MaximumTearsPerStep=int(g.integers(1, 200)))
    return grid, chain, tear, times


@pytest.mark.parametrize("seed", [0, 2, 7, 16, 63])
def test_random_motions_keep_every_property_at_every_step(seed):
    """Many events of every kind, one after the other, on every cell type: the properties
    of check_torn_mesh after each step (these seeds once pinned pieces together: cuts
    through points snapped onto the frontier overlapped a face of the cell they split)."""
    grid, chain, tear, times = random_scene(seed)
    for t in times:
        out, surface = at(tear, t)
        check_torn_mesh(grid, out, surface)


@pytest.mark.parametrize("cell_type, method, stretch_rate, settings", [
    (VTK_TETRA, "MethodToMean", -0.25, dict(ElongationThreshold=0.0, CompressionThreshold=0.8)),
    (VTK_TETRA, "MethodToMean", 0.45, dict(ElongationThreshold=1.5)),
    (VTK_HEXAHEDRON, "MethodToMean", 0.45, dict(ElongationThreshold=1.5)),
    (VTK_WEDGE, "MethodToShapeMatching", 0.45, dict(ElongationThreshold=1.5))])
def test_no_tear_cuts_off_a_sliver(cell_type, method, stretch_rate, settings):
    """Seeded motions that tear a box of 30-180 cells into pieces (the scenes of the digests):
    no fragment of fewer than 4 cells, the parts of an area that met the rest of it through
    edges or points only (which no particle holds) staying with the other side (before, three
    of these motions left fragments of 1 and 3 cells)."""
    from test_scene_digests import Scene, _enum, _set
    s = Scene(cell_type, stretch_rate=stretch_rate)
    flood = _enum(s.flood(), "MetricToTopological")
    flood.SetMaximumNumberOfParticles(6)
    selection = _enum(s.filter(flood), "ModeToCount")
    selection.SetCount(3)
    tear = _set(s.tear(_enum(s.motion_map(selection), method)), **settings)
    for time in (1.0, 2.0):
        out, _ = at(tear, time)
        sizes = numpy.bincount(numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_Fragment")))
        assert len(sizes) > 1 or time == 1.0, "the motion tears"
        assert sizes.min() >= 4, "time %g: fragments of %s cells" % (time, sorted(sizes.tolist()))


def test_a_step_without_a_tear_shares_the_cells_and_moves_only_the_points():
    """Paper 4.3: the topology and the association change only when a tear does. A step
    without one shares the cells and the point and cell data of the step before (the same
    arrays) and gives new points and displacements; the result is the fresh tear's."""
    grid = mesh_of(VTK_TETRA, (8, 2, 2))
    rest = numpy.array([[x + 0.5, 1.0, 1.0] for x in range(8)])
    left, right = numpy.array([-1.0, 0.2, 0.0]), numpy.array([2.0, 0.0, -0.3])
    times = [0.0, 1.0, 2.0, 3.0]
    motion = Motion(times, [rest + numpy.where(rest[:, :1] < 4, left * t, right * t) for t in times])
    tear = tear_of(Chain(producer(grid), motion, k=1), motion, ElongationThreshold=1.2)
    seen = []
    for t in times:
        assert tear.UpdateTimeStep(t)
        out = tear.GetOutput()
        events = out.GetFieldData().GetArray("MGM_TearEvents").GetNumberOfTuples()
        # (the arrays themselves, held: the same object or another, never a freed one's place)
        seen.append((events, out.GetCells().GetConnectivityArray(), out.GetPointData().GetArray("MGM_ParticleIds"),
                     out.GetPointData().GetArray("MGM_Displacement"), points_of(out).copy(),
                     tear.GetOutputDataObject(1).GetCellData().GetArray("MGM_CrackFace")))
    print("events by step:", [s[0] for s in seen])
    assert seen[0][0] == 0 and seen[1][0] > 0 and seen[2][0] == seen[3][0] == seen[1][0], "tears at t = 1 only"
    assert seen[1][1] is not seen[0][1], "a tear gives new cells"
    for before, after in ((seen[1], seen[2]), (seen[2], seen[3])):
        assert after[1] is before[1] and after[2] is before[2] and after[5] is before[5], "not shared"
        assert after[3] is not before[3] and not numpy.array_equal(after[4], before[4]), "the points did not move"
    fresh = tear_of(Chain(producer(grid), motion, k=1), motion, ElongationThreshold=1.2)
    assert fresh.UpdateTimeStep(times[-1])
    numpy.testing.assert_array_equal(points_of(fresh.GetOutput()), seen[3][4])
    numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(fresh.GetOutput().GetCells().GetConnectivityArray()),
                                     numpy_support.vtk_to_numpy(tear.GetOutput().GetCells().GetConnectivityArray()))


def test_a_jump_to_a_kept_step_replays_no_step_and_gives_the_walked_frame():
    """After one walk forward, the tear keeps a checkpoint at every step (this mesh is
    small): a jump back, or forward past the current step, starts from the checkpoint of
    the step asked for and runs no step of the walk again (the motion map runs once, for
    the input at that time); each frame is the one the walk gave, bit for bit."""
    grid = mesh_of(VTK_TETRA, (8, 2, 2))
    rest = numpy.array([[x + 0.5, 1.0, 1.0] for x in range(8)])
    left, right = numpy.array([-1.0, 0.2, 0.0]), numpy.array([2.0, 0.0, -0.3])
    times = [float(t) for t in range(12)]
    # (tears at t = 1, then the halves move apart: quiet steps)
    motion = Motion(times, [rest + numpy.where(rest[:, :1] < 4, left * t, right * t) for t in times])
    chain = Chain(producer(grid), motion, k=1)
    tear = tear_of(chain, motion, ElongationThreshold=1.2)
    walked = []
    for t in times:
        assert tear.UpdateTimeStep(t)
        walked.append((points_of(tear.GetOutput()).copy(), tear.GetOutput().GetNumberOfCells()))
    runs = []
    chain.motion.AddObserver("EndEvent", lambda *_: runs.append(1))
    for k in (9, 3, 10, 0, 6, 11, 1):
        runs.clear()
        assert tear.UpdateTimeStep(times[k])
        out = tear.GetOutput()
        numpy.testing.assert_array_equal(points_of(out), walked[k][0], err_msg="frame %d" % k)
        assert out.GetNumberOfCells() == walked[k][1]
        assert len(runs) <= 1, "the jump to %d ran %d steps again" % (k, len(runs))


def test_a_threshold_change_walks_again_only_from_the_first_step_it_changes():
    """Paper 4.3's thresholds: after a walk, a new elongation threshold keeps the steps before
    the first whose events it changes (no pair's ratio between the two thresholds) and
    walks the later ones again; every frame is then the fresh tear's with that threshold. A
    change of nothing that tears (the threads) walks nothing again."""
    grid = mesh_of(VTK_TETRA, (8, 2, 2))
    rest = numpy.array([[x + 0.5, 1.0, 1.0] for x in range(8)])
    times = [float(t) for t in range(12)]
    # the right half slides away slowly: the pair across the middle passes 1.2 at t = 5
    motion = Motion(times, [rest + numpy.outer(rest[:, 0] > 4, [0.05 * t, 0.0, 0.0]) for t in times])

    def tear_with(threshold):
        chain = Chain(producer(grid), motion, k=1)
        return chain, tear_of(chain, motion, ElongationThreshold=threshold)

    chain, tear = tear_with(1.2)
    for t in times:
        assert tear.UpdateTimeStep(t)
    runs = []
    chain.motion.AddObserver("EndEvent", lambda *_: runs.append(1))
    for threshold in (1.3, 1.15, 1.3):
        runs.clear()
        tear.SetElongationThreshold(threshold)
        assert tear.UpdateTimeStep(times[-1])
        walked_again = len(runs)
        _, fresh = tear_with(threshold)
        for t in times[::-1]:
            assert tear.UpdateTimeStep(t) and fresh.UpdateTimeStep(t)
            a, b = tear.GetOutput(), fresh.GetOutput()
            numpy.testing.assert_array_equal(points_of(a), points_of(b), err_msg="t = %g, %g" % (t, threshold))
            assert a.GetNumberOfCells() == b.GetNumberOfCells()
            assert (a.GetFieldData().GetArray("MGM_TearEvents").GetNumberOfTuples() ==
                    b.GetFieldData().GetArray("MGM_TearEvents").GetNumberOfTuples())
        print("threshold -> %g: %d of %d steps walked again" % (threshold, walked_again, len(times)))
        assert 0 < walked_again < len(times) - 2, "walked %d steps again" % walked_again
    runs.clear()
    tear.SetNumberOfThreads(1)
    assert tear.UpdateTimeStep(times[-1])
    assert len(runs) <= 1, "a change of the threads walked %d steps again" % len(runs)
