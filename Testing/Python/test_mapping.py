# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkMGMMapping (ParaView's MGM Mapping): the four stages in one filter, set by a preset,
with overrides; the same output as the explicit chain, under the same time rules."""
import numpy
import pytest

import mgm
from mgm_testing import Errors, data_file, particle_reader, point_array, points_of, read_mesh

PRESETS = ["ACF07-SOFA", "MHHR07", "MKN04", "Fig7-AtLeast10-SplineRBF", "Fig8-ShapeMatching-Clusters"]


class Both:
    """The beam pulled apart (Data/beam-motion.csv), through MGM Mapping and through the chain."""

    def __init__(self, preset):
        self.mesh, self.particles = read_mesh("beam.vtu"), particle_reader(data_file("beam-motion.csv"))
        self.mapping = mgm.vtkMGMMapping()
        self.mapping.SetInputConnection(self.mesh.GetOutputPort())
        self.mapping.SetSourceConnection(self.particles.GetOutputPort())
        self.mapping.SetPreset(preset)
        self.stages = [mgm.vtkMGMFlood(), mgm.vtkMGMFilter(), mgm.vtkMGMMotionMap(), mgm.vtkMGMTear()]
        self.stages[0].SetInputConnection(self.mesh.GetOutputPort())
        for previous, stage in zip(self.stages, self.stages[1:]):
            stage.SetInputConnection(previous.GetOutputPort())
        for stage in self.stages:
            stage.SetSourceConnection(self.particles.GetOutputPort())
        mgm.apply_preset(preset, *self.stages)
        self.times = mgm.time_steps(self.particles)

    def mapped(self, t):
        assert self.mapping.UpdateTimeStep(t)
        return self.mapping.GetOutput()

    def chained(self, t):
        assert self.stages[-1].UpdateTimeStep(t)
        return self.stages[-1].GetOutput()


def same(a, b):
    assert a.GetNumberOfCells() == b.GetNumberOfCells()
    numpy.testing.assert_array_equal(points_of(a), points_of(b))
    for name in ("MGM_SourcePointId", "MGM_ParticleIds"):
        numpy.testing.assert_array_equal(point_array(a, name), point_array(b, name))
    fragments = [numpy.asarray(x.GetCellData().GetArray("MGM_Fragment")) for x in (a, b)]
    numpy.testing.assert_array_equal(*fragments)


@pytest.mark.parametrize("preset", PRESETS)
def test_the_same_output_as_the_chain(preset):
    both = Both(preset)
    assert mgm.time_steps(both.mapping) == both.times
    for t in both.times[::7] + [both.times[-1]]:
        same(both.mapped(t), both.chained(t))


def test_the_preset_fills_the_stages_and_overrides_win():
    both = Both("ACF07-SOFA")
    both.mapped(both.times[3])
    motion = both.mapping.GetMotionMapStage()
    assert motion.GetMethod() == motion.BARYCENTRIC
    assert both.mapping.GetFilterStage().GetMode() == mgm.vtkMGMFilter.NON_PLANAR
    assert both.mapping.GetMethod() == -1  # "from the preset"
    both.mapping.SetMethod(motion.MEAN)  # an override: the rest stays the preset's
    both.mapped(both.times[3])
    assert motion.GetMethod() == motion.MEAN
    assert both.mapping.GetFilterStage().GetMode() == mgm.vtkMGMFilter.NON_PLANAR
    both.stages[2].SetMethodToMean()
    same(both.mapped(both.times[-1]), both.chained(both.times[-1]))
    both.mapping.SetMethod(-1)  # back to the preset's
    both.mapping.SetPreset("MHHR07")  # another preset: its settings, nothing left of the first
    both.mapped(both.times[3])
    assert motion.GetMethod() == motion.MEAN
    assert both.mapping.GetFilterStage().GetMode() == mgm.vtkMGMFilter.NEAREST


def test_custom_is_the_stages_defaults():
    both = Both("ACF07-SOFA")
    both.mapping.SetPreset("Custom")
    both.mapped(both.times[1])
    defaults = mgm.vtkMGMMotionMap(), mgm.vtkMGMFilter()
    assert both.mapping.GetMotionMapStage().GetMethod() == defaults[0].GetMethod()
    assert both.mapping.GetFilterStage().GetMode() == defaults[1].GetMode()


def test_the_rest_stages_run_once_while_time_moves():
    both = Both("ACF07-SOFA")
    runs = {"flood": 0, "filter": 0}
    both.mapping.GetFloodStage().AddObserver("EndEvent", lambda *_: runs.__setitem__("flood", runs["flood"] + 1))
    both.mapping.GetFilterStage().AddObserver("EndEvent", lambda *_: runs.__setitem__("filter", runs["filter"] + 1))
    for t in both.times + both.times[::-1]:
        both.mapped(t)
    assert runs == {"flood": 1, "filter": 1}


@pytest.mark.parametrize("preset", ["ACF07-SOFA", "Fig7-AtLeast10-GaussianRBF"])
def test_a_setting_runs_again_only_the_stages_it_is_a_setting_of(preset):
    """A tear threshold runs the tear again (and the motion map for the steps the tear walks
    again), not the flood or the filter; the motion method runs the motion map and the tear,
    not the flood or the filter (the preset's kernel, made again, is the same kernel); the
    output is the chain's with those settings."""
    both = Both(preset)
    runs = {"flood": 0, "filter": 0, "motion": 0, "tear": 0}
    for name, stage in (("flood", both.mapping.GetFloodStage()), ("filter", both.mapping.GetFilterStage()),
                        ("motion", both.mapping.GetMotionMapStage()), ("tear", both.mapping.GetTearStage())):
        stage.AddObserver("EndEvent", lambda *_, name=name: runs.__setitem__(name, runs[name] + 1))
    t = both.times[-1]
    both.mapped(t)
    for change, chain_change, ran in (
            (lambda m: m.SetElongationThreshold(1.1), lambda s: s[3].SetElongationThreshold(1.1),
             ({"tear"}, {"tear", "motion"})),
            (lambda m: m.SetMethod(2), lambda s: s[2].SetMethodToWeightedMean(), ({"motion", "tear"},))):
        for name in runs:
            runs[name] = 0
        change(both.mapping)
        chain_change(both.stages)
        out = both.mapped(t)
        assert {name for name, n in runs.items() if n > 0} in ran, runs
        same(out, both.chained(t))


def test_tear_off_gives_the_motion_map():
    both = Both("ACF07-SOFA")
    both.mapping.TearOff()
    t = both.times[-1]
    out = both.mapped(t)
    assert both.stages[2].UpdateTimeStep(t)
    numpy.testing.assert_array_equal(points_of(out), points_of(both.stages[2].GetOutput()))
    assert out.GetCellData().GetArray("MGM_Fragment") is None


def test_an_unknown_preset_names_the_presets():
    both = Both("ACF07-SOFA")
    both.mapping.SetPreset("SOFA")
    errors = Errors(both.mapping)
    both.mapping.UpdateTimeStep(both.times[1])
    assert "no preset named 'SOFA'" in errors.text() and "ACF07-SOFA" in errors.text()
    assert both.mapping.GetOutput().GetNumberOfPoints() == 0


def test_progress_is_reported():
    both = Both("MHHR07")
    seen = []
    both.mapping.AddObserver("ProgressEvent", lambda caller, _: seen.append(caller.GetProgress()))
    both.mapped(both.times[-1])
    assert len(seen) >= 3 and seen[-1] == 1.0 and seen == sorted(seen)


def test_a_preset_change_leaves_nothing_of_the_previous_preset():
    """Every pair of presets (Custom included): A, then B, gives what a fresh B gives."""
    from mgm_testing import Motion, inside_beam, rng
    generator = rng(2701)
    rest = inside_beam(generator, 30)
    moved = rest + numpy.outer(rest[:, 0] > 5, [1.5, 0, 0]) + generator.normal(0, 0.02, rest.shape)
    mesh, motion = read_mesh("beam.vtu"), Motion([0.0, 1.0], [rest, moved])
    names = ["Custom"] + [p.name for p in mgm.presets()]

    def mapping(preset):
        m = mgm.vtkMGMMapping()
        m.SetInputConnection(mesh.GetOutputPort())
        m.SetSourceConnection(motion.GetOutputPort())
        m.SetPreset(preset)
        m.SetTear(True)
        return m

    fresh = {}
    for name in names:
        m = mapping(name)
        assert m.UpdateTimeStep(1.0), name
        fresh[name] = m.GetOutput()
    for first in names:
        m = mapping(first)
        assert m.UpdateTimeStep(1.0), first
        for second in names:
            if second == first:
                continue
            m.SetPreset(second)
            assert m.UpdateTimeStep(1.0), "%s then %s" % (first, second)
            out, expected = m.GetOutput(), fresh[second]
            assert out.GetNumberOfPoints() == expected.GetNumberOfPoints(), "%s then %s" % (first, second)
            numpy.testing.assert_array_equal(points_of(out), points_of(expected), err_msg="%s then %s" % (first, second))
