# SPDX-License-Identifier: GPL-3.0-or-later
"""Progress and abort: the stages report their progress from their outer loops, and an abort
asked for from a progress observer (as ParaView's cancel button does) stops the work with
an empty output, no error, and nothing half done: the next update gives what a fresh
pipeline gives."""
import numpy
import pytest
from mgm_testing import Chain, Errors, Motion, data_file, inside_beam, point_array, points_of, read_mesh, rng, tear_of

import mgm


class Stopper:
    """Records an algorithm's progress and asks it, once, to abort past `at`."""

    def __init__(self, algorithm, at):
        self.algorithm, self.at, self.armed, self.seen = algorithm, at, True, []
        algorithm.AddObserver("ProgressEvent", self.on_progress)

    def on_progress(self, algorithm, _event):
        self.seen.append(algorithm.GetProgress())
        if self.armed and algorithm.GetProgress() >= self.at:
            self.armed, self.fired_at = False, algorithm.GetProgress()
            algorithm.AbortExecuteOn()


def pulled_beam(frames):
    g = rng(5101)
    rest = inside_beam(g, 16)
    positions = [rest + numpy.outer(rest[:, 0] > 5, [0.06 * t, 0, 0]) for t in range(frames)]
    motion = Motion(range(frames), positions)
    chain = Chain(read_mesh("beam.vtu"), motion, k=4, count=2)
    return chain, tear_of(chain, motion, ElongationThreshold=1.3)


def test_an_aborted_tear_walk_leaves_nothing_half_done():
    chain, tear = pulled_beam(40)
    stopper = Stopper(tear, 0.5)
    errors = Errors(tear, chain.motion)
    tear.UpdateTimeStep(39)
    assert tear.GetOutput().GetNumberOfPoints() == 0, "the aborted tear left an output"
    assert not errors.messages, errors.text()
    steps = [p for p in stopper.seen if 0 < p < 1]
    assert len(set(steps)) >= 15, "progress reported at %d steps only" % len(set(steps))
    assert steps == sorted(steps), "progress went back"
    assert not tear.GetAbortExecute(), "the abort flag stayed set"
    tear.UpdateTimeStep(39)
    _, fresh = pulled_beam(40)
    fresh.UpdateTimeStep(39)
    done, expected = tear.GetOutput(), fresh.GetOutput()
    assert done.GetNumberOfPoints() == expected.GetNumberOfPoints() > 0
    numpy.testing.assert_array_equal(points_of(done), points_of(expected))
    numpy.testing.assert_array_equal(numpy.asarray(point_array(done, "MGM_SourcePointId")),
                                     numpy.asarray(point_array(expected, "MGM_SourcePointId")))
    assert expected.GetFieldData().GetArray("MGM_TearEvents").GetNumberOfTuples() > 0, "the beam should tear"


@pytest.mark.parametrize("metric", ["Geometric", "Topological", "Hybrid"])
def test_a_flood_reports_its_progress_from_inside_the_flood(metric):
    """The elephant's flood (52k tetrahedra, its 47 particles, 8 best): at least 10 steps of
    progress between 0 and 1, never going back, and the same weights as without an observer."""
    elephant = read_mesh("elephant.vtu")
    particles = mgm.vtkMGMParticleReader()
    particles.SetFileName(data_file("elephant-motion.csv"))
    floods = []
    for watched in (True, False):
        flood = mgm.vtkMGMFlood()
        flood.SetInputConnection(elephant.GetOutputPort())
        flood.SetSourceConnection(particles.GetOutputPort())
        getattr(flood, "SetMetricTo" + metric)()
        flood.SetMaximumNumberOfParticles(8)
        stopper = Stopper(flood, 2.0) if watched else None  # (never aborts)
        flood.Update()
        floods.append((flood, stopper))
    steps = [p for p in floods[0][1].seen if 0 < p < 1]
    print("%s flood: %d progress steps" % (metric, len(set(steps))))
    assert len(set(steps)) >= 10, "progress reported at %d steps only" % len(set(steps))
    assert steps == sorted(steps), "progress went back"
    numpy.testing.assert_array_equal(numpy.asarray(point_array(floods[0][0].GetOutput(), "MGM_FloodWeights")),
                                     numpy.asarray(point_array(floods[1][0].GetOutput(), "MGM_FloodWeights")))


def test_an_aborted_flood_and_an_aborted_simulation():
    source = mgm.vtkMGMMassInteractionSource()
    source.SetScenarioToPullApart()
    source.SetLatticeSpacing(0.5)
    stopper = Stopper(source, 0.3)
    errors = Errors(source)
    source.Update()
    assert source.GetOutput().GetNumberOfPoints() == 0 and not errors.messages, errors.text()
    assert any(0.2 < p < 0.4 for p in stopper.seen), stopper.seen
    source.UpdateTimeStep(1.0)
    fresh = mgm.vtkMGMMassInteractionSource()
    fresh.SetScenarioToPullApart()
    fresh.SetLatticeSpacing(0.5)
    fresh.UpdateTimeStep(1.0)
    numpy.testing.assert_array_equal(points_of(source.GetOutput()), points_of(fresh.GetOutput()))

    beam = read_mesh("beam.vtu")  # kept: a port does not keep its algorithm alive
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(beam.GetOutputPort())
    flood.SetSourceConnection(fresh.GetOutputPort())
    flood.SetMetricToTopological()
    stopper = Stopper(flood, 0.5)
    errors = Errors(flood)
    flood.Update()
    assert flood.GetOutput().GetNumberOfPoints() == 0 and not errors.messages, errors.text()
    stopper.seen.clear()
    flood.Update()
    assert flood.GetOutput().GetNumberOfPoints() > 0 and not errors.messages, errors.text()
    inner = [p for p in stopper.seen if 0 < p < 1]
    assert len(inner) >= 3 and inner == sorted(inner), stopper.seen


def test_an_aborted_csv_reading_keeps_nothing(tmp_path):
    from mgm_testing import particle_reader, write_motion_csv
    g = rng(5102)
    rest = g.uniform(0, 1, (200, 3))
    path = write_motion_csv(tmp_path / "long.csv", range(60), range(200), [rest + 0.01 * t for t in range(60)])
    reader = particle_reader(path)
    stopper = Stopper(reader, 0.3)
    reader.UpdateInformation()
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
    info = reader.GetOutputInformation(0)
    assert not info.Has(vtkStreamingDemandDrivenPipeline.TIME_STEPS()), "a stopped reading gave time steps"
    assert len(set(p for p in stopper.seen if 0 < p < 1)) >= 20, "progress every 1 % of the rows"
    reader.UpdateTimeStep(59)
    assert len(mgm.time_steps(reader)) == 60
    numpy.testing.assert_allclose(points_of(reader.GetOutput()), rest + 0.59, atol=1e-12)


def mapping_of(mesh, motion, preset):
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(0, mesh.GetOutputPort())
    mapping.SetInputConnection(1, motion.GetOutputPort())
    mapping.SetPreset(preset)
    mapping.SetTear(True)
    return mapping


STAGES = ("flood", "filter", "motion", "tear", "mapping")


def aborted_pipeline(stage):
    """The pulled beam's chain and tear, or MGM Mapping on the same inputs: (the stage to
    abort, the last algorithm)."""
    chain, tear = pulled_beam(40)
    if stage == "mapping":
        mapping = mapping_of(chain.mesh, chain.motion, "PKA05")
        return mapping, mapping, (chain, tear)
    return (tear if stage == "tear" else getattr(chain, stage)), tear, (chain, tear)


@pytest.mark.parametrize("stage", STAGES)
@pytest.mark.parametrize("at", [0.0, 0.3, 0.6, 0.95])
def test_after_an_abort_at_any_progress_point_the_next_update_is_a_fresh_one(stage, at):
    target, last, keep = aborted_pipeline(stage)
    stopper = Stopper(target, at)
    watched = [target, last] + ([keep[0].flood, keep[0].filter, keep[0].motion] if stage != "mapping" else [])
    errors = Errors(*watched)
    last.UpdateTimeStep(39)
    # (an abort asked at the last progress event, 1, comes when the work is done)
    if not stopper.armed and stopper.fired_at < 1.0:
        assert last.GetOutput().GetNumberOfPoints() == 0, "%s aborted at %g: the last stage went on" % (stage, at)
    assert not errors.messages, "an abort reported as an error:\n" + errors.text()
    assert not target.GetAbortExecute(), "the abort flag stayed set"
    last.UpdateTimeStep(39)
    fresh, fresh_last, _keep = aborted_pipeline(stage)
    fresh_last.UpdateTimeStep(39)
    done, expected = last.GetOutput(), fresh_last.GetOutput()
    assert done.GetNumberOfPoints() == expected.GetNumberOfPoints() > 0, "%s aborted at %g: %d points, fresh %d" % (
        stage, at, done.GetNumberOfPoints(), expected.GetNumberOfPoints())
    numpy.testing.assert_array_equal(points_of(done), points_of(expected))
    for name in ("MGM_SourcePointId", "MGM_ParticleIds"):
        numpy.testing.assert_array_equal(numpy.asarray(point_array(done, name)),
                                         numpy.asarray(point_array(expected, name)))


def test_an_abort_at_every_progress_event_then_an_update_is_a_fresh_one():
    chain, tear = pulled_beam(40)
    mapping = mapping_of(chain.mesh, chain.motion, "PKA05")
    tag = mapping.AddObserver("ProgressEvent", lambda algorithm, _event: algorithm.AbortExecuteOn())
    for _ in range(5):
        mapping.UpdateTimeStep(39)
        assert mapping.GetOutput().GetNumberOfPoints() == 0
    mapping.RemoveObserver(tag)
    mapping.UpdateTimeStep(39)
    fresh = mapping_of(chain.mesh, chain.motion, "PKA05")
    fresh.UpdateTimeStep(39)
    assert mapping.GetOutput().GetNumberOfPoints() == fresh.GetOutput().GetNumberOfPoints() > 0
    numpy.testing.assert_array_equal(points_of(mapping.GetOutput()), points_of(fresh.GetOutput()))
