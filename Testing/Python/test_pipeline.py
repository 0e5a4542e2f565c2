# SPDX-License-Identifier: GPL-3.0-or-later
"""The Flood -> Filter -> MotionMap chain through `import mgm`, against numpy references."""
import numpy
from mgm_testing import (Chain, inside_beam, nearest, particle_reader, point_array, points_of, rng,
                      write_motion_csv)
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as Pipeline

import mgm

TIMES = [0.0, 0.5, 1.0, 1.5]


def random_motion(tmp_path, seed, n=12, ids=None):
    """n particles inside the beam, moved randomly at each time; returns csv path, ids, positions."""
    g = rng(seed)
    rest = inside_beam(g, n)
    ids = list(range(n)) if ids is None else ids
    frames = [rest] + [rest + g.normal(scale=0.3, size=rest.shape) for _ in TIMES[1:]]
    return write_motion_csv(tmp_path / "motion.csv", TIMES, ids, frames), ids, frames


def test_direct_mapping_matches_numpy(beam, tmp_path):
    csv, ids, frames = random_motion(tmp_path, seed=101, ids=[10 + 3 * i for i in range(12)])
    chain = Chain(beam, particle_reader(csv), k=4)
    rest = points_of(beam.GetOutput())
    order, distances = nearest(rest, frames[0], 4)
    for f, time in enumerate(TIMES):
        out = chain.at(time)
        expected = rest + (frames[f] - frames[0])[order[:, 0]]
        numpy.testing.assert_allclose(points_of(out), expected, rtol=0, atol=1e-12)
        numpy.testing.assert_allclose(point_array(out, "MGM_Displacement"), expected - rest, atol=1e-12)
    id_of = numpy.array(ids)
    numpy.testing.assert_array_equal(point_array(out, "MGM_FloodIds"), id_of[order])
    numpy.testing.assert_allclose(point_array(out, "MGM_FloodWeights"), distances, atol=1e-12)
    numpy.testing.assert_array_equal(point_array(out, "MGM_ParticleIds"), id_of[order[:, 0]])
    # clusters: vertices with the same nearest particle, numbered in the particles' order
    clusters = point_array(out, "MGM_Cluster")
    _, inverse = numpy.unique(order[:, 0], return_inverse=True)
    numpy.testing.assert_array_equal(clusters, inverse)


def test_count_and_mean_matches_numpy(beam, tmp_path):
    csv, _, frames = random_motion(tmp_path, seed=202)
    chain = Chain(beam, particle_reader(csv), k=6, count=3)
    rest = points_of(beam.GetOutput())
    order, _ = nearest(rest, frames[0], 3)
    out = chain.at(TIMES[2])
    expected = rest + (frames[2] - frames[0])[order].mean(axis=1)
    numpy.testing.assert_allclose(points_of(out), expected, atol=1e-12)
    assert point_array(out, "MGM_ParticleIds").shape == (rest.shape[0], 3)


def test_translation_follows_the_best_particle(beam, tmp_path):
    csv, _, frames = random_motion(tmp_path, seed=303)
    chain = Chain(beam, particle_reader(csv), k=6, count=3,
                  method="Translation")
    rest = points_of(beam.GetOutput())
    order, _ = nearest(rest, frames[0], 1)
    out = chain.at(TIMES[3])
    numpy.testing.assert_allclose(points_of(out), rest + (frames[3] - frames[0])[order[:, 0]], atol=1e-12)


def test_rigid_translation_is_reproduced(beam, tmp_path):
    g = rng(404)
    rest = inside_beam(g, 9)
    shift = numpy.array([0.7, -0.2, 1.1])
    csv = write_motion_csv(tmp_path / "rigid.csv", [0, 1], range(9), [rest, rest + shift])
    for count, method in ((None, "Mean"), (4, "Mean"), (4, "Translation")):
        chain = Chain(beam, particle_reader(csv), k=4, count=count,
                      method=method)
        numpy.testing.assert_allclose(points_of(chain.at(1)), points_of(beam.GetOutput()) + shift,
                                      rtol=0, atol=1e-12)


def test_influence_coefficients_change_the_selection(beam):
    """Figure 3: a particle's coefficient scales its weights before filtering."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    g = rng(505)
    positions = inside_beam(g, 6)
    influence = g.uniform(0.3, 3.0, size=6)
    particles = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in positions:
        pts.InsertNextPoint(*p)
    particles.SetPoints(pts)
    array = vtkDoubleArray()
    array.SetName("Influence")
    for c in influence:
        array.InsertNextValue(c)
    particles.GetPointData().AddArray(array)
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(beam.GetOutputPort())
    flood.SetInputData(1, particles)
    flood.SetMaximumNumberOfParticles(6)
    selection = mgm.vtkMGMFilter()
    selection.SetInputConnection(flood.GetOutputPort())
    selection.SetInputData(1, particles)
    selection.SetModeToNearest()
    selection.Update()
    rest = points_of(beam.GetOutput())
    scaled = numpy.linalg.norm(rest[:, None, :] - positions[None], axis=2) * influence[None, :]
    numpy.testing.assert_array_equal(point_array(selection.GetOutput(), "MGM_ParticleIds"), scaled.argmin(axis=1))
    numpy.testing.assert_allclose(point_array(selection.GetOutput(), "MGM_Weights"), scaled.min(axis=1), atol=1e-12)


def test_time_steps_flow_and_snap(beam, tmp_path):
    csv, _, frames = random_motion(tmp_path, seed=606)
    particles = particle_reader(csv)
    chain = Chain(beam, particles)
    assert mgm.time_steps(chain.motion) == TIMES
    chain.flood.UpdateInformation()
    assert not chain.flood.GetOutputInformation(0).Has(Pipeline.TIME_STEPS())
    chain.filter.UpdateInformation()
    assert not chain.filter.GetOutputInformation(0).Has(Pipeline.TIME_STEPS())
    at_1 = points_of(chain.at(1.0)).copy()
    between = chain.at(1.2)  # shows the last step at or before it
    numpy.testing.assert_array_equal(points_of(between), at_1)
    assert between.GetInformation().Get(between.DATA_TIME_STEP()) == 1.2
    before = points_of(chain.at(-5.0))
    numpy.testing.assert_array_equal(before, points_of(beam.GetOutput()))


def test_scrubbing_back_and_forth_gives_the_same_frames(beam, tmp_path):
    csv, _, _ = random_motion(tmp_path, seed=707)
    chain = Chain(beam, particle_reader(csv))
    first_pass = {t: points_of(chain.at(t)).copy() for t in TIMES}
    for t in [1.5, 0.0, 1.0, 0.5, 1.5, 0.5]:
        numpy.testing.assert_array_equal(points_of(chain.at(t)), first_pass[t])


def test_flood_runs_once_while_time_moves(beam, tmp_path):
    csv, _, _ = random_motion(tmp_path, seed=808)
    chain = Chain(beam, particle_reader(csv))
    runs = {"flood": 0, "filter": 0}
    chain.flood.AddObserver("EndEvent", lambda *_: runs.__setitem__("flood", runs["flood"] + 1))
    chain.filter.AddObserver("EndEvent", lambda *_: runs.__setitem__("filter", runs["filter"] + 1))
    for t in TIMES + TIMES[::-1]:
        chain.at(t)
    assert runs == {"flood": 1, "filter": 1}


def test_shared_source_after_a_flood_change(beam, tmp_path):
    """DESIGN.md: Flood re-executing at the first time must not hand MotionMap the rest shape."""
    csv, _, frames = random_motion(tmp_path, seed=909)
    chain = Chain(beam, particle_reader(csv), k=4)
    rest = points_of(beam.GetOutput())
    order, _ = nearest(rest, frames[0], 1)
    expected = rest + (frames[2] - frames[0])[order[:, 0]]
    numpy.testing.assert_allclose(points_of(chain.at(TIMES[2])), expected, atol=1e-12)
    for k in (5, 3):
        chain.flood.SetMaximumNumberOfParticles(k)  # Flood must re-execute, at the first time step
        out = chain.at(TIMES[2])
        assert point_array(out, "MGM_FloodIds").shape[1] == k
        numpy.testing.assert_allclose(points_of(out), expected, atol=1e-12)
    chain.filter.SetInfluenceArrayName("")  # no influence array; and the same for Filter
    numpy.testing.assert_allclose(points_of(chain.at(TIMES[2])), expected, atol=1e-12)


def test_particles_are_matched_by_id(beam, tmp_path):
    """Rows in another order at each frame, ids not contiguous: matching is by ParticleId."""
    g = rng(1001)
    rest = inside_beam(g, 8)
    moved = rest + g.normal(scale=0.2, size=rest.shape)
    ids = [50, 7, 12, 3, 99, 41, 8, 20]
    perm = g.permutation(8)
    path = tmp_path / "shuffled.csv"
    with open(path, "w") as out:
        out.write("id,x,y,z,time\n")
        for i in range(8):
            out.write("%d,%r,%r,%r,0\n" % ((ids[i],) + tuple(rest[i])))
        for i in perm:
            out.write("%d,%r,%r,%r,1\n" % ((ids[i],) + tuple(moved[i])))
    chain = Chain(beam, particle_reader(path))
    base = points_of(beam.GetOutput())
    order, _ = nearest(base, rest, 1)
    numpy.testing.assert_allclose(points_of(chain.at(1)), base + (moved - rest)[order[:, 0]], atol=1e-12)
    numpy.testing.assert_array_equal(point_array(chain.at(1), "MGM_ParticleIds"), numpy.array(ids)[order[:, 0]])
