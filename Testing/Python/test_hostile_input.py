# SPDX-License-Identifier: GPL-3.0-or-later
"""Hostile input: every case ends in a clear message (what, where, what to do) and an
empty output, or in a correct result, within bounded time and memory. The cases that
used to hang or abort run in a child process with a time limit and a memory cap, so that
a regression fails its test instead of stopping the suite."""
import os
import resource
import subprocess
import sys
import textwrap

import numpy
import pytest
from mgm_testing import (Chain, Errors, Motion, inside_beam, particle_reader, point_array, points_of, producer,
                         read_mesh, rng, tear_of)
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkPolyData, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkCleanPolyData
from vtkmodules.vtkFiltersSources import vtkCubeSource

import mgm

NAN, INF = float("nan"), float("inf")


def isolated(body, seconds=60, memory_gib=4):
    """Run `body` (Python, with mgm_testing's names imported) in a child process; returns its
    standard output and error. Fails if the child runs out of time, memory, or crashes.
    Under AddressSanitizer (the sanitize preset preloads it), whose shadow memory needs a
    large address space, the cap is on resident memory instead."""
    env = os.environ.copy()
    sanitized = "libasan" in env.get("LD_PRELOAD", "")
    if sanitized:
        env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":hard_rss_limit_mb=%d" % (memory_gib << 10)

    def limits():
        if not sanitized:
            cap = memory_gib << 30
            resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    script = "from mgm_testing import *\nfrom vtkmodules.util import numpy_support\nimport mgm, numpy\n" + textwrap.dedent(body)
    try:
        child = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                               timeout=seconds, preexec_fn=limits, env=env)
    except subprocess.TimeoutExpired:
        pytest.fail("still running after %d s: it hangs" % seconds)
    assert child.returncode == 0, "exit %d\n%s\n%s" % (child.returncode, child.stdout, child.stderr[-3000:])
    return child.stdout + child.stderr



def particle_set(positions, ids=None, id_array=None):
    points = vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(numpy.asarray(positions, dtype=float), deep=1))
    data = vtkPolyData()
    data.SetPoints(points)
    if id_array is not None:
        data.GetPointData().AddArray(id_array)
    elif ids is not None:
        array = numpy_support.numpy_to_vtkIdTypeArray(numpy.asarray(ids, dtype=numpy.int64), deep=1)
        array.SetName("ParticleId")
        data.GetPointData().AddArray(array)
    return data


def watched_update(algorithm, *watched, time=None):
    errors = Errors(algorithm, *watched)
    if time is None:
        algorithm.Update()
    else:
        algorithm.UpdateTimeStep(time)
    return errors.text()


# ---- hangs ---------------------------------------------------------------------------

@pytest.mark.parametrize("failure", ["nan", "inf", "missing particle", "fewer particles"])
def test_tear_returns_when_the_motion_map_fails_at_a_later_step(failure):
    out = isolated("""
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        failure = %r

        class Frames(Motion):
            # frame 2 is bad: a NaN or inf position, a particle missing (ids kept), or one
            # particle fewer and no ParticleId (matched by index)
            def RequestData(self, request, inInfo, outInfo):
                Motion.RequestData(self, request, inInfo, outInfo)
                out = vtkPolyData.GetData(outInfo)
                if out.GetInformation().Get(out.DATA_TIME_STEP()) != 2:
                    return 1
                points = numpy.array(self.positions[2])
                if failure in ("nan", "inf"):
                    points[2, 0] = numpy.nan if failure == "nan" else numpy.inf
                    out.GetPoints().SetData(numpy_support.numpy_to_vtk(points, deep=1))
                else:
                    out.GetPoints().SetData(numpy_support.numpy_to_vtk(points[:5], deep=1))
                    ids = out.GetPointData().GetArray("ParticleId")
                    ids.SetNumberOfTuples(5)
                    if failure == "fewer particles":
                        out.GetPointData().RemoveArray("ParticleId")
                return 1

        rest = inside_beam(rng(41), 6)
        motion = Frames([0, 1, 2, 3], [rest, rest + 0.1, rest + 0.2, rest + 0.3])
        chain = Chain(read_mesh("beam.vtu"), motion)
        tear = tear_of(chain, motion)
        errors = Errors(chain.motion, tear)
        for t in (3.0, 1.0, 2.5):
            tear.UpdateTimeStep(t)
            print("points at", t, tear.GetOutput().GetNumberOfPoints())
        print(errors.text())
    """ % failure)
    assert "points at 3.0 0" in out and "points at 2.5 0" in out, out
    assert "points at 1.0 0" not in out, out  # the steps before the bad one still work
    assert "MGM Motion Map: at time step 2," in out, out


def test_csv_with_an_infinite_or_nan_time_is_refused(tmp_path):
    for text in ("0,1,0,0,0\ninf,1,1,1,1\n", "nan,1,0,0,0\n1,1,0,0,0\n", "0,1,0,0,0\n-inf,1,0,0,0\n"):
        path = tmp_path / "motion.csv"
        path.write_text(text)
        reader = particle_reader(path)
        message = watched_update(reader)
        assert "is not finite" in message and "motion.csv:" in message, message


@pytest.mark.parametrize("spacing", [0.0, -1.0, 1e-9, 1e-6, 1e-3, 0.02])
def test_lattice_spacing_that_would_not_fit_is_refused_with_its_estimate(spacing):
    out = isolated("""
        source = mgm.vtkMGMMassInteractionSource()
        source.SetLatticeSpacing(%r)
        e = Errors(source)
        source.Update()
        print("masses", source.GetOutput().GetNumberOfPoints())
        print(e.text())
    """ % spacing, seconds=60)
    assert "masses 0" in out and "a lattice of spacing" in out and "MiB" in out, out
    assert "MGM_MEMORY_LIMIT_MIB" in out and "raise LatticeSpacing" in out, out


@pytest.mark.parametrize("setting", ["StepsPerOutput", "NumberOfOutputs", "NumberOfSamples"])
def test_int_max_steps_outputs_or_samples_are_refused(setting):
    out = isolated("""
        source = mgm.vtkMGMMassInteractionSource()
        source.SetScenarioToPullApart()
        if %r == "NumberOfSamples": source.SetNetworkToSampled()
        getattr(source, "Set" + %r)(2**31 - 1)
        e = Errors(source)
        source.Update()
        print("masses", source.GetOutput().GetNumberOfPoints())
        print(e.text())
    """ % (setting, setting), seconds=60)
    assert "masses 0" in out, out
    expected = {"StepsPerOutput": "integration steps", "NumberOfOutputs": "output frames",
                "NumberOfSamples": "sampled masses"}[setting]
    assert expected in out, out


def cube_surface():
    cube = vtkCubeSource()
    clean = vtkCleanPolyData()
    clean.SetInputConnection(cube.GetOutputPort())
    clean.Update()
    return clean.GetOutput()


@pytest.mark.parametrize("settings,expected", [
    ({"RadiusEdgeRatio": 0.5}, "below 1.1"),
    ({"RadiusEdgeRatio": 0.9}, "below 1.1"),
    ({"MaximumVolume": 1e-12, "PreserveSurface": False}, "tetrahedra"),
    ({"MaximumVolume": 1e-12, "PreserveSurface": True}, "tetrahedra"),
    ({"scale": 1e40}, "within +-1e15"),
])
def test_tetrahedralize_settings_tetgen_would_not_end_on_are_refused(settings, expected):
    out = isolated("""
        from vtkmodules.vtkFiltersCore import vtkCleanPolyData
        from vtkmodules.vtkFiltersSources import vtkCubeSource
        from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
        from vtkmodules.vtkCommonTransforms import vtkTransform
        settings = %r
        cube = vtkCubeSource(); clean = vtkCleanPolyData(); clean.SetInputConnection(cube.GetOutputPort())
        port = clean.GetOutputPort()
        if "scale" in settings:
            transform = vtkTransform(); transform.Scale(settings.pop("scale"), 1, 1)
            cube.SetOutputPointsPrecision(1)  # doubles: 1e40 overflows float
            scaled = vtkTransformPolyDataFilter(); scaled.SetTransform(transform)
            scaled.SetOutputPointsPrecision(1)
            scaled.SetInputConnection(port); port = scaled.GetOutputPort()
        t = mgm.vtkMGMTetrahedralize(); t.SetInputConnection(port)
        for name, value in settings.items(): getattr(t, "Set" + name)(value)
        e = Errors(t)
        t.Update()
        print("cells", t.GetOutput().GetNumberOfCells())
        print(e.text())
    """ % settings, seconds=60)
    assert "cells 0" in out and expected in out, out


# ---- crashes -------------------------------------------------------------------------

@pytest.mark.parametrize("k", [10 ** 6, 2 ** 31 - 1])
def test_flood_k_beyond_the_particles_is_capped_at_their_number(k):
    beam = read_mesh("beam.vtu")
    positions = inside_beam(rng(5), 8)
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(beam.GetOutputPort())
    source = producer(particle_set(positions))
    flood.SetSourceConnection(source.GetOutputPort())
    flood.SetMaximumNumberOfParticles(k)
    flood.Update()
    ids = point_array(flood.GetOutput(), "MGM_FloodIds")
    assert ids.shape[1] == 8 and (ids >= 0).all()  # every node sees every particle


def association_scene(array_name):
    """The chain's filter output with one id of the association changed to 999."""
    beam = read_mesh("beam.vtu")
    positions = inside_beam(rng(6), 5)
    particles = producer(particle_set(positions, ids=[10, 11, 12, 13, 14]))
    chain = Chain(beam, particles)
    chain.filter.Update()
    tampered = vtkUnstructuredGrid()
    tampered.DeepCopy(chain.flood.GetOutput() if array_name == "MGM_FloodIds" else chain.filter.GetOutput())
    tampered.GetPointData().GetArray(array_name).SetComponent(7, 0, 999)
    return tampered, particles


def test_an_association_naming_a_missing_particle_is_refused_by_the_filter():
    tampered, particles = association_scene("MGM_FloodIds")
    s = mgm.vtkMGMFilter()
    mesh = producer(tampered)
    s.SetInputConnection(mesh.GetOutputPort())
    s.SetSourceConnection(particles.GetOutputPort())
    message = watched_update(s)
    assert "names particle 999 (tuple 7" in message and s.GetOutput().GetNumberOfPoints() == 0, message


def test_an_association_naming_a_missing_particle_is_refused_by_the_motion_map():
    tampered, particles = association_scene("MGM_ParticleIds")
    m = mgm.vtkMGMMotionMap()
    mesh = producer(tampered)
    m.SetInputConnection(mesh.GetOutputPort())
    m.SetSourceConnection(particles.GetOutputPort())
    message = watched_update(m)
    assert "names particle 999 (tuple 7" in message and m.GetOutput().GetNumberOfPoints() == 0, message


@pytest.mark.parametrize("case", ["nan unused point", "inf point, repair", "triangle to 99, repair",
                                  "triangle to -1, repair", "triangle to 99"])
def test_tetrahedralize_refuses_points_and_triangles_that_crashed_tetgen_or_cgal(case):
    out = isolated("""
        from vtkmodules.vtkFiltersCore import vtkCleanPolyData
        from vtkmodules.vtkFiltersSources import vtkCubeSource
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        case = %r
        cube = vtkCubeSource(); clean = vtkCleanPolyData(); clean.SetInputConnection(cube.GetOutputPort()); clean.Update()
        surface = vtkPolyData(); surface.DeepCopy(clean.GetOutput())
        if "nan" in case: surface.GetPoints().InsertNextPoint(numpy.nan, 0, 0)
        if "inf" in case: surface.GetPoints().SetPoint(3, numpy.inf, 0, 0)
        if "99" in case or "-1" in case:
            surface.GetPolys().GetConnectivityArray().SetValue(2, 99 if "99" in case else -1)
        t = mgm.vtkMGMTetrahedralize(); t.SetInputData(surface)
        t.SetRepairSelfIntersections("repair" in case)
        e = Errors(t)
        t.Update()
        print("cells", t.GetOutput().GetNumberOfCells())
        print(e.text())
    """ % case)
    assert "cells 0" in out, out
    expected = "refers to point" if "triangle" in case else ("coordinate nan" if "nan" in case else "coordinate inf")
    assert expected in out, out


# ---- silent wrong or non-finite results ----------------------------------------------

def test_negative_particle_ids_in_a_csv_are_refused(tmp_path):
    path = tmp_path / "motion.csv"
    path.write_text("".join("%d,%d,%r,0,0\n" % (t, i, 1.0 + i) for t in (0, 1) for i in range(-6, 0)))
    message = watched_update(particle_reader(path))
    assert "particle id -6 is negative" in message and "motion.csv:1" in message, message


@pytest.mark.parametrize("value", [NAN, 1e30, -3.0, 2.5])
def test_float_particle_ids_that_are_not_ids_are_refused(value):
    ids = vtkDoubleArray()
    ids.SetName("ParticleId")
    for v in (0.0, 1.0, value, 3.0):
        ids.InsertNextValue(v)
    flood = mgm.vtkMGMFlood()
    mesh = read_mesh("beam.vtu")
    flood.SetInputConnection(mesh.GetOutputPort())
    source = producer(particle_set(inside_beam(rng(7), 4), id_array=ids))
    flood.SetSourceConnection(source.GetOutputPort())
    message = watched_update(flood)
    assert "ParticleId array" in message and "point 2" in message and "renumber" in message, message
    assert flood.GetOutput().GetNumberOfPoints() == 0


def test_a_two_component_particle_id_array_is_refused():
    ids = vtkIdTypeArray()
    ids.SetName("ParticleId")
    ids.SetNumberOfComponents(2)
    ids.SetNumberOfTuples(4)
    ids.Fill(1)
    flood = mgm.vtkMGMFlood()
    mesh = read_mesh("beam.vtu")
    flood.SetInputConnection(mesh.GetOutputPort())
    source = producer(particle_set(inside_beam(rng(8), 4), id_array=ids))
    flood.SetSourceConnection(source.GetOutputPort())
    message = watched_update(flood)
    assert "has 2 components; it needs 1" in message, message


def test_csv_ids_above_2_to_53_stay_distinct(tmp_path):
    path = tmp_path / "motion.csv"
    big = 2 ** 53
    path.write_text("".join("%d,%d,%d,0,0\n" % (t, big + i, i) for t in (0, 1) for i in range(3)))
    reader = particle_reader(path)
    reader.Update()
    ids = point_array(reader.GetOutput(), "ParticleId")
    assert list(ids) == [big, big + 1, big + 2]


def test_particles_at_1e300_are_refused():
    flood = mgm.vtkMGMFlood()
    mesh = read_mesh("beam.vtu")
    flood.SetInputConnection(mesh.GetOutputPort())
    positions = inside_beam(rng(9), 4)
    positions[1] = [1e300, 0, 0]
    source = producer(particle_set(positions))
    flood.SetSourceConnection(source.GetOutputPort())
    message = watched_update(flood)
    assert "particle 1 (point 1) has a coordinate beyond 1e150" in message, message


@pytest.mark.parametrize("path_kind", ["file", "directory"])
def test_mass_network_files_with_non_finite_or_negative_values_are_refused(tmp_path, path_kind):
    cases = {
        "mass nan 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0\n": "non-finite position",
        "mass 0 0 0 1\nmass inf 0 0 1\nlink 0 1 10 0\n": "non-finite position",
        "mass 0 0 0 1\nmass 1e300 0 0 1\nlink 0 1 10 0\n": "coordinate beyond",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0 inf\n": "rest length inf",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0 nan\n": "rest length nan",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0 -2\n": "rest length -2 is negative",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0 1 -0.5\n": "breaking elongation -0.5",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0 1 0 nan\n": "plastic yield nan",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0\ngravity 0 0 nan\n": "gravity z is nan",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0\ngravity inf 0 0\n": "gravity x is inf",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0\nfloor nan\n": "floor height is nan",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 0 1 10 0\nfloor 0 -4\n": "floor has stiffness -4",
        "mass 0 0 0 1\nmass 1 0 0 1\nlink 1 1 10 0\n": "does not join two different masses",
    }
    if path_kind == "directory":
        source = mgm.vtkMGMMassInteractionSource()
        source.SetNetworkFileName(str(tmp_path))
        message = watched_update(source)
        assert "it is a directory" in message, message
        return
    for text, expected in cases.items():
        path = tmp_path / "network.txt"
        path.write_text(text)
        source = mgm.vtkMGMMassInteractionSource()
        source.SetNetworkFileName(str(path))
        message = watched_update(source)
        assert expected in message and source.GetOutput().GetNumberOfPoints() == 0, (text, message)


@pytest.mark.parametrize("name,value", [("Mass", NAN), ("Stiffness", INF), ("Gravity", (0, 0, NAN)),
                                        ("TimeStep", NAN), ("LatticeSpacing", NAN), ("Drag", INF),
                                        ("Bounds", (0, NAN, 0, 1, 0, 1)), ("FloorHeight", NAN)])
def test_mass_source_parameters_that_are_not_finite_are_refused(name, value):
    source = mgm.vtkMGMMassInteractionSource()
    setter = getattr(source, "Set" + name)
    setter(*value) if isinstance(value, tuple) else setter(value)
    message = watched_update(source)
    assert "the parameter " + name in message and source.GetOutput().GetNumberOfPoints() == 0, message


def test_maximum_volume_not_met_with_preserve_surface_is_an_error():
    t = mgm.vtkMGMTetrahedralize()
    t.SetInputData(cube_surface())
    t.SetMaximumVolume(0.01)
    message = watched_update(t)
    assert "MaximumVolume 0.01 is not met" in message and "PreserveSurface" in message, message
    t.SetPreserveSurface(False)
    t.Update()
    assert t.GetOutput().GetNumberOfCells() > 100


def tear_scene():
    beam = read_mesh("beam.vtu")
    g = rng(10)
    rest = inside_beam(g, 6)
    motion = Motion([0, 1], [rest, rest + 0.1])
    chain = Chain(beam, motion)
    return chain, motion


@pytest.mark.parametrize("stage,name", [("tear", "ElongationThreshold"), ("tear", "CompressionThreshold"),
                                        ("flood", "Cutoff"), ("kernel", "ShapeParameter"),
                                        ("motion", "Beta"), ("tetrahedralize", "RadiusEdgeRatio"),
                                        ("tetrahedralize", "MaximumVolume")])
def test_nan_parameters_are_refused_by_name(stage, name):
    if stage == "tetrahedralize":
        algorithm = mgm.vtkMGMTetrahedralize()
        algorithm.SetInputData(cube_surface())
        watched = ()
    else:
        chain, motion = tear_scene()
        algorithm = tear_of(chain, motion)
        target = {"tear": algorithm, "flood": chain.flood, "motion": chain.motion,
                  "kernel": chain.motion.GetKernel()}[stage]
        getattr(chain.motion, "SetMethodToWeightedMean")()
        watched = (chain.flood, chain.filter, chain.motion)
    target = algorithm if stage in ("tear", "tetrahedralize") else target
    getattr(target, "Set" + name)(NAN)
    message = watched_update(algorithm, *watched, time=None if stage == "tetrahedralize" else 1.0)
    assert name in message and "nan" in message, message
    assert algorithm.GetOutput().GetNumberOfPoints() == 0


def test_update_time_step_nan_is_refused():
    chain, motion = tear_scene()
    tear = tear_of(chain, motion)
    for algorithm in (chain.motion, tear):
        message = watched_update(algorithm, chain.motion, time=NAN)
        assert "the requested time is NaN" in message, message
        assert algorithm.GetOutput().GetNumberOfPoints() == 0
    tear.UpdateTimeStep(1.0)  # and a number works again
    assert tear.GetOutput().GetNumberOfPoints() > 0


# ---- out-of-bounds reads -------------------------------------------------------------

def test_short_particle_arrays_are_refused():
    beam = read_mesh("beam.vtu")
    positions = inside_beam(rng(11), 5)
    short = vtkDoubleArray()
    short.SetNumberOfTuples(2)
    short.Fill(1.0)
    for role, name in (("ParticleId", "ParticleId"), ("Influence", "Influence"), ("omega", "omega")):
        data = particle_set(positions)
        array = vtkIdTypeArray() if role == "ParticleId" else vtkDoubleArray()
        array.SetName(name)
        array.SetNumberOfTuples(2)
        array.Fill(1)
        data.GetPointData().AddArray(array)
        chain = Chain(beam, producer(data))
        chain.motion.SetMethodToShapeMatching()
        chain.motion.SetShapeMatchingWeightArrayName("omega")
        message = watched_update(chain.motion, chain.flood, chain.filter, time=0.0)
        assert "has 2 values for 5" in message, (role, message)
        assert chain.motion.GetOutput().GetNumberOfPoints() == 0


@pytest.mark.parametrize("which", ["node", "arc"])
def test_short_hybrid_weight_arrays_are_refused(which):
    grid = vtkUnstructuredGrid()
    grid.DeepCopy(read_mesh("beam.vtu").GetOutput())
    array = vtkDoubleArray()
    array.SetName("w")
    array.SetNumberOfTuples(3)
    array.Fill(1.0)
    grid.GetPointData().AddArray(array)
    flood = mgm.vtkMGMFlood()
    flood.SetInputData(grid)
    source = producer(particle_set(inside_beam(rng(12), 4)))
    flood.SetSourceConnection(source.GetOutputPort())
    flood.SetMetricToHybrid()
    getattr(flood, "SetNodeWeightArrayName" if which == "node" else "SetArcWeightArrayName")("w")
    message = watched_update(flood)
    assert "'w' has 3 values for %d" % grid.GetNumberOfPoints() in message, message


def test_a_tampered_displacement_is_refused_by_the_tear():
    chain, motion = tear_scene()
    chain.motion.UpdateTimeStep(1.0)
    tampered = vtkUnstructuredGrid()
    tampered.DeepCopy(chain.motion.GetOutput())
    tampered.GetPointData().GetArray("MGM_Displacement").SetNumberOfTuples(10)
    tear = mgm.vtkMGMTear()
    tear.SetInputData(tampered)
    tear.SetSourceConnection(motion.GetOutputPort())
    message = watched_update(tear)
    assert "MGM_Displacement has 10 values" in message, message


@pytest.mark.parametrize("bad", [-1, 99])
def test_a_cell_naming_a_missing_point_is_refused(bad):
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]:
        points.InsertNextPoint(*p)
    grid.SetPoints(points)
    grid.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
    grid.InsertNextCell(VTK_TETRA, 4, [1, 2, 3, bad])
    flood = mgm.vtkMGMFlood()
    flood.SetInputData(grid)
    source = producer(particle_set([[0.2, 0.2, 0.2]]))
    flood.SetSourceConnection(source.GetOutputPort())
    message = watched_update(flood)
    assert "cell 1 refers to point %d but the mesh has 5 points" % bad in message, message


def test_a_cell_with_too_few_points_for_its_type_is_refused():
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        points.InsertNextPoint(*p)
    grid.SetPoints(points)
    grid.InsertNextCell(VTK_TETRA, 3, [0, 1, 2])
    flood = mgm.vtkMGMFlood()
    flood.SetInputData(grid)
    source = producer(particle_set([[0.2, 0.2, 0.2]]))
    flood.SetSourceConnection(source.GetOutputPort())
    message = watched_update(flood)
    assert "cell 0 (vtkTetra) has 3 points; its type has 4" in message, message
    # among many cells (checked in parallel): the first one named
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    for c in range(6000):
        if c in (3001, 4500):
            grid.InsertNextCell(VTK_TETRA, 5 if c == 3001 else 3, [0, 1, 2, 3, 0][:5 if c == 3001 else 3])
        else:
            grid.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
    flood.SetInputData(grid)
    message = watched_update(flood)
    assert "cell 3001 (vtkTetra) has 5 points; its type has 4" in message, message


# ---- weak messages -------------------------------------------------------------------

def test_csv_with_byte_order_mark_cr_tabs_or_semicolons_reads(tmp_path):
    texts = ["\ufefftime,id,x,y,z\n0,1,0,0,0\n1,1,1,2,3\n", "time,id,x,y,z\r0,1,0,0,0\r1,1,1,2,3\r",
             "time\tid\tx\ty\tz\n0\t1\t0\t0\t0\n1\t1\t1\t2\t3\n", "time;id;x;y;z\n0;1;0;0;0\n1;1;1;2;3\n"]
    for k, text in enumerate(texts):
        path = tmp_path / ("m%d.csv" % k)
        path.write_bytes(text.encode("utf-8"))
        reader = particle_reader(path)
        assert reader.CanReadFile(str(path)), text
        reader.UpdateTimeStep(1.0)
        assert list(points_of(reader.GetOutput())[0]) == [1, 2, 3], text


def test_csv_messages_are_short_and_repeated_columns_are_refused(tmp_path):
    path = tmp_path / "long.csv"
    path.write_text("0,1,0,0," + "9" * (10 * 1000 * 1000) + "x\n")
    message = watched_update(particle_reader(path))
    assert len(message) < 2000 and "characters)" in message, message[:500]
    path = tmp_path / "twice.csv"
    path.write_text("time,id,x,y,z,x\n0,1,0,0,0,5\n")
    message = watched_update(particle_reader(path))
    assert "columns 3 ('x') and 6 ('x') both name the x" in message, message


@pytest.mark.parametrize("links,expected", [
    ([(0.0, 1.0)], "has 2 components"),
    ("text", "type string"),
    ([(2.0, 2.0, 0.0)], "joins two different particle ids"),
    ([(0.5, 1.0, 0.0)], "joins two different particle ids"),
])
def test_broken_links_of_the_wrong_shape_or_to_itself_are_refused(links, expected):
    from vtkmodules.vtkCommonCore import vtkStringArray
    chain, motion = tear_scene()

    class Links(Motion):
        def RequestData(self, request, inInfo, outInfo):
            Motion.RequestData(self, request, inInfo, outInfo)
            out = vtkPolyData.GetData(outInfo)
            out.GetFieldData().RemoveArray("BrokenLinks")
            if links == "text":
                array = vtkStringArray()
                array.InsertNextValue("0 1")
            else:
                array = numpy_support.numpy_to_vtk(numpy.array(links, dtype=float), deep=1)
            array.SetName("BrokenLinks")
            out.GetFieldData().AddArray(array)
            return 1
    linked = Links(motion.times, motion.positions)
    chain = Chain(read_mesh("beam.vtu"), linked)
    tear = tear_of(chain, linked)
    message = watched_update(tear, time=1.0)
    assert expected in message and tear.GetOutput().GetNumberOfPoints() == 0, message


def test_inside_volume_with_no_particle_inside_says_so():
    beam = read_mesh("beam.vtu")
    outside = inside_beam(rng(13), 4) + [20.0, 0, 0]
    chain = Chain(beam, producer(particle_set(outside)))
    chain.filter.SetModeToInsideVolume()
    message = watched_update(chain.filter, chain.flood)
    assert "none of the 4 particles lies inside a volume" in message and "internal" not in message, message


def test_a_misspelt_influence_array_is_an_error():
    beam = read_mesh("beam.vtu")
    chain = Chain(beam, producer(particle_set(inside_beam(rng(14), 4))))
    chain.filter.SetInfluenceArrayName("Influense")
    message = watched_update(chain.filter, chain.flood)
    assert "no point array named 'Influense'" in message, message
