# SPDX-License-Identifier: GPL-3.0-or-later
"""The built-in mass-interaction source and the motion writers, through `import mgm`."""
import math

import numpy
import pytest
from mgm_testing import Chain, Errors, data_file, particle_reader, point_array, points_of, read_mesh
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkCellLocator

import mgm


def source(scenario=None, **settings):
    s = mgm.vtkMGMMassInteractionSource()
    if scenario:
        getattr(s, "SetScenarioTo" + scenario)()
    s.SetLatticeSpacing(settings.pop("LatticeSpacing", 0.5))
    for name, value in settings.items():
        if isinstance(value, (tuple, list)):
            getattr(s, "Set" + name)(*value)
        else:
            getattr(s, "Set" + name)(value)
    return s


def frames(s):
    """(time, points, intact link count, broken links) of every frame."""
    out = []
    for t in mgm.time_steps(s):
        s.UpdateTimeStep(t)
        o = s.GetOutput()
        broken = numpy_support.vtk_to_numpy(o.GetFieldData().GetArray("BrokenLinks")).reshape(-1, 3)
        out.append((t, points_of(o).copy(), o.GetNumberOfLines(), broken.copy()))
    return out


def test_time_steps_arrays_and_links():
    s = source("PullApart", TimeStep=0.002, StepsPerOutput=10, NumberOfOutputs=30)
    assert mgm.time_steps(s) == pytest.approx([0.02 * f for f in range(30)], abs=1e-15)
    s.UpdateTimeStep(0.2)
    out = s.GetOutput()
    assert out.GetInformation().Get(out.DATA_TIME_STEP()) == pytest.approx(0.2)
    n = out.GetNumberOfPoints()
    assert n == 21 * 5 * 5 and out.GetNumberOfVerts() == n
    numpy.testing.assert_array_equal(point_array(out, "ParticleId"), numpy.arange(n))
    assert point_array(out, "Velocity").shape == (n, 3)


def test_pull_apart_tears_in_the_middle_and_never_heals():
    history = frames(source("PullApart"))
    broken = history[-1][3]
    assert len(broken) > 0
    rest = history[0][1]
    middle = 5.0 + 0.25  # a quarter spacing past the middle
    for a, b, _ in broken:
        xa, xb = rest[int(a), 0], rest[int(b), 0]
        assert (xa - middle) * (xb - middle) < 0, "a link away from the middle broke"
    for (t0, _, lines0, broken0), (t1, _, lines1, broken1) in zip(history, history[1:]):
        assert lines1 <= lines0 and len(broken1) >= len(broken0), "a broken link healed"
        numpy.testing.assert_array_equal(broken1[: len(broken0)], broken0)
    times = broken[:, 2]
    assert set(times) <= set(t for t, *_ in history), "break times are output times"
    ends = history[-1][1][:, 0]
    assert ends.min() == pytest.approx(-1.5) and ends.max() == pytest.approx(11.5)  # 1.3 x the length


def test_the_default_source_moves_as_pull_apart_does():
    """A source as it comes (as ParaView's MGM Mass Interaction does) is the pull-apart
    scenario on Data/beam.vtu's box: it moves and tears, frame for frame as PullApart."""
    default, pulled = frames(mgm.vtkMGMMassInteractionSource()), frames(source("PullApart", LatticeSpacing=1.0))
    assert mgm.vtkMGMMassInteractionSource().GetScenario() == mgm.vtkMGMMassInteractionSource.PULL_APART
    moved = numpy.abs(default[-1][1] - default[0][1]).max()
    print("the default source: %d masses, moved up to %.3g, %d links broken" % (
        len(default[0][1]), moved, len(default[-1][3])))
    assert moved > 1.0 and len(default[-1][3]) > 0
    for (_, a, _, broken_a), (_, b, _, broken_b) in zip(default, pulled):
        numpy.testing.assert_array_equal(a, b)
        numpy.testing.assert_array_equal(broken_a, broken_b)


def test_drop_lands_on_the_floor():
    history = frames(source("Drop"))
    lowest = min(p[:, 2].min() for _, p, _, _ in history)
    floor = -1.0 - 0.25 * 2.0
    assert history[0][1][:, 2].min() == pytest.approx(-1.0)
    assert floor - 0.1 < lowest < -1.0, "it falls, and the floor stops it"


def test_twist_turns_the_end_a_quarter_turn():
    last = frames(source("Twist"))[-1][1]
    first = frames(source("Twist"))[0][1]
    far = numpy.isclose(first[:, 0], 10.0)
    # a quarter turn about the x axis through (y, z) = (0, 0): (y, z) -> (-z, y)
    numpy.testing.assert_allclose(last[far][:, 1], -first[far][:, 2], atol=1e-12)
    numpy.testing.assert_allclose(last[far][:, 2], first[far][:, 1], atol=1e-12)
    fixed = numpy.isclose(first[:, 0], 0.0)
    numpy.testing.assert_array_equal(last[fixed], first[fixed])


def test_plastic_bend_stays_bent():
    """The far end is turned 45 degrees over the first half, then let go: it stays bent."""
    history = frames(source("PlasticBend", NumberOfOutputs=120))
    tip = numpy.isclose(history[0][1][:, 0], 10.0)
    released = history[60][1][tip].mean(axis=0)  # t = 1.2 s, just after the release
    numpy.testing.assert_allclose(released[[0, 2]], [10 * math.cos(math.pi / 4), -10 * math.sin(math.pi / 4)],
                                  atol=0.05)
    last = history[-1][1][tip].mean(axis=0)
    assert last[2] < 0.9 * released[2], "the bar sprang back: the links did not yield"
    fixed = numpy.isclose(history[0][1][:, 0], 0.0)
    numpy.testing.assert_array_equal(history[-1][1][fixed], history[0][1][fixed])


def test_identical_parameters_give_identical_motions():
    a, b = frames(source("Drop")), frames(source("Drop"))
    for (ta, pa, la, ba), (tb, pb, lb, bb) in zip(a, b):
        assert ta == tb and la == lb
        numpy.testing.assert_array_equal(pa, pb)
        numpy.testing.assert_array_equal(ba, bb)


def test_networks_inside_a_mesh():
    elephant = read_mesh("elephant.vtu")
    locator = vtkCellLocator()
    locator.SetDataSet(elephant.GetOutput())
    locator.BuildLocator()
    for network, extra in (("Lattice", {"LatticeSpacing": 0.08}), ("Sampled", {"NumberOfSamples": 80})):
        s = source(**extra)
        getattr(s, "SetNetworkTo" + network)()
        s.SetNumberOfNeighbors(5)
        s.SetInputConnection(elephant.GetOutputPort())
        s.UpdateTimeStep(0)
        out = s.GetOutput()
        assert out.GetNumberOfPoints() > 30, network
        for p in points_of(out):
            assert locator.FindCell(list(p)) >= 0, "%s: a mass outside the elephant" % network
        if network == "Sampled":
            assert out.GetNumberOfPoints() == 80
            degree = numpy.bincount(numpy_support.vtk_to_numpy(out.GetLines().GetConnectivityArray()), minlength=80)
            assert degree.min() >= 5


def test_network_file(tmp_path):
    path = tmp_path / "pendulum.txt"
    path.write_text("# a pendulum\nmass 0 0 0 1 fixed\nmass 1 0 0 0.5\nlink 0 1 200 0.1\ngravity 0 0 -9.81\n")
    s = mgm.vtkMGMMassInteractionSource()
    s.SetNetworkFileName(str(path))
    history = frames(s)
    lengths = [numpy.linalg.norm(p[1] - p[0]) for _, p, _, _ in history]
    assert max(lengths) > 1.0 and all(numpy.array_equal(p[0], [0, 0, 0]) for _, p, _, _ in history)
    path.write_text("mass 0 0 0 1\nlink 0 7 1 1\n")
    s.Modified()
    errors = Errors(s)
    s.Update()
    assert "link 0 (0-7) does not join two different masses" in errors.text(), errors.text()
    path.write_text("mass 0 0 0\n")
    s.Modified()
    s.Update()
    assert "pendulum.txt:1:" in errors.text(), errors.text()


@pytest.mark.parametrize("setting,value,expected", [
    ("Mass", -1.0, "masses must be finite and > 0"),
    ("Stiffness", -3.0, "stiffness -3"),
    ("TimeStep", 0.05, "stability bound"),
    ("Bounds", (0, -1, 0, -1, 0, -1), "no masses"),
])
def test_bad_networks_are_refused(setting, value, expected):
    s = source(**{setting: value})
    errors = Errors(s)
    s.Update()
    assert expected in errors.text(), errors.text()
    assert s.GetOutput().GetNumberOfPoints() == 0


def test_stability_bound_is_in_the_message():
    s = source(TimeStep=1.0)
    errors = Errors(s)
    s.Update()
    bound = source()
    bound.Update()
    assert "%g" % bound.GetStableTimeStep() in errors.text(), errors.text()


@pytest.mark.parametrize("extension", ["csv", "pvd"])
def test_motion_round_trip_is_exact(tmp_path, extension):
    s = source("Twist", NumberOfOutputs=12)
    writer = mgm.vtkMGMParticleWriter()
    writer.SetInputConnection(s.GetOutputPort())
    writer.SetFileName(str(tmp_path / ("motion." + extension)))
    assert writer.Write() == 1
    if extension == "csv":
        reader = particle_reader(writer.GetFileName())
    else:
        from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
        reader = vtkPVDReader()
        reader.SetFileName(writer.GetFileName())
    assert mgm.time_steps(reader) == mgm.time_steps(s)
    for t in mgm.time_steps(s):
        s.UpdateTimeStep(t)
        reader.UpdateTimeStep(t)
        back = reader.GetOutputDataObject(0)
        numpy.testing.assert_array_equal(points_of(back), points_of(s.GetOutput()))
        numpy.testing.assert_array_equal(point_array(back, "ParticleId"), point_array(s.GetOutput(), "ParticleId"))
    if extension == "csv":  # and CSV -> motion -> CSV gives the same file
        again = mgm.vtkMGMParticleWriter()
        again.SetInputConnection(reader.GetOutputPort())
        again.SetFileName(str(tmp_path / "again.csv"))
        assert again.Write() == 1
        assert (tmp_path / "again.csv").read_text() == (tmp_path / "motion.csv").read_text()


def test_the_beam_follows_a_built_in_motion(beam):
    """The MGM chain fed by the source: the direct mapping of the pull-apart motion."""
    s = source("PullApart")
    chain = Chain(beam, s, k=2)
    last = mgm.time_steps(s)[-1]
    moved = points_of(chain.at(last))
    assert moved[:, 0].min() == pytest.approx(-1.5) and moved[:, 0].max() == pytest.approx(11.5)
