# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input: a clear message (what, where, what to do), no crash, and the pipeline
recovers once the input is fixed."""
import numpy
from mgm_testing import Chain, Errors, Motion, inside_beam, particle_reader, points_of, producer, rng, write_motion_csv
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkPolyData, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

import mgm


def good_motion(tmp_path, name="motion.csv"):
    g = rng(11)
    rest = inside_beam(g, 5)
    return write_motion_csv(tmp_path / name, [0, 1], range(5), [rest, rest + 0.1])



def failed_update(chain, *algorithms, time=1.0):
    # The update's return value reports the first pipeline pass only (a second pass may
    # follow, see DESIGN.md's shared source): judge by the messages and the output.
    errors = Errors(chain.flood, chain.filter, chain.motion, *algorithms)
    chain.motion.UpdateTimeStep(time)
    assert errors.messages, "no error was reported"
    assert chain.motion.GetOutput().GetNumberOfPoints() == 0
    return errors.text()


def test_mesh_with_no_cells(tmp_path):
    grid = vtkUnstructuredGrid()
    grid.SetPoints(vtkPoints())
    chain = Chain(producer(grid), particle_reader(good_motion(tmp_path)))
    message = failed_update(chain)
    assert "the mesh has no cells" in message and "vtkMGMTetrahedralize" in message, message


def test_mesh_of_surface_cells_only(tmp_path):
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0)]:
        points.InsertNextPoint(*p)
    grid.SetPoints(points)
    grid.InsertNextCell(VTK_TRIANGLE, 3, [0, 1, 2])
    chain = Chain(producer(grid), particle_reader(good_motion(tmp_path)))
    message = failed_update(chain)
    assert "none is volumetric" in message and "1 cells" in message, message


def test_no_particles(beam):
    empty = vtkPolyData()
    empty.SetPoints(vtkPoints())
    chain = Chain(beam, producer(empty))
    errors = Errors(chain.flood, chain.motion)
    assert not chain.motion.Update()
    assert "have no points" in errors.text() and "port 1" in errors.text(), errors.text()


def test_nan_in_particle_positions(beam, tmp_path):
    g = rng(12)
    rest = inside_beam(g, 5)
    bad = rest.copy()
    bad[3, 1] = numpy.nan
    # (a CSV with a NaN is refused by the reader: the stages get such particles from other
    # sources) NaN at rest: the flood refuses it
    chain = Chain(beam, Motion([0, 1], [bad, rest]))
    message = failed_update(chain, time=0)
    assert "particle 3" in message and "non-finite" in message, message
    # NaN at a later frame: the motion map refuses that frame, the others still map
    chain = Chain(beam, Motion([0, 1, 2], [rest, bad, rest + 1]))
    message = failed_update(chain, time=1)
    assert "time step 1" in message and "particle 3" in message, message
    numpy.testing.assert_allclose(points_of(chain.at(2)), points_of(beam.GetOutput()) + 1, atol=1e-12)


def test_csv_with_a_malformed_line(beam, tmp_path):
    path = tmp_path / "broken.csv"
    path.write_text("time,id,x,y,z\n0,0,1,0,0\n0,1,2,0,0\n1,0,1.5,zero,0\n1,1,2,0,0\n")
    reader = particle_reader(path)
    chain = Chain(beam, reader)
    message = failed_update(chain, reader)
    assert "broken.csv:4:" in message and "'zero'" in message, message
    path.write_text("time,id,x,y,z\n0,0,1,0,0\n0,1,2,0,0\n1,0,1.5,0,0\n1,1,2,0,0\n")
    reader.Modified()  # fixed: the same pipeline now maps
    assert chain.at(1).GetNumberOfPoints() == beam.GetOutput().GetNumberOfPoints()


def test_missing_file(beam, tmp_path):
    reader = particle_reader(tmp_path / "nowhere.csv")
    chain = Chain(beam, reader)
    errors = Errors(reader, chain.motion)
    assert not chain.motion.Update()
    assert "cannot open" in errors.text() and "nowhere.csv" in errors.text(), errors.text()


def test_file_replaced_by_a_missing_one(tmp_path):
    """A reader pointed from a good motion to a path that cannot be read gives no
    particles and no time steps: nothing of the previous file stays on view."""
    good = tmp_path / "good.csv"
    good.write_text("time,id,x,y,z\n0,0,1,0,0\n0,1,2,0,0\n1,0,1.5,0,0\n1,1,2,0,0\n")
    reader = particle_reader(good)
    reader.UpdateTimeStep(1.0)
    assert reader.GetOutput().GetNumberOfPoints() == 2
    for broken in ("nowhere.csv", "broken.csv"):
        (tmp_path / "broken.csv").write_text("time,id,x,y,z\n0,0,1,zero,0\n")
        reader.SetFileName(str(tmp_path / broken))
        errors = Errors(reader)
        reader.UpdateTimeStep(1.0)
        assert errors.messages, "no error for " + broken
        assert reader.GetOutput().GetNumberOfPoints() == 0, "%s: the old particles stay" % broken
        info = reader.GetOutputInformation(0)
        assert not info.Has(vtkStreamingDemandDrivenPipeline.TIME_STEPS()), "%s: the old time steps stay" % broken
    reader.SetFileName(str(good))  # and back: the good file again
    reader.UpdateTimeStep(1.0)
    assert reader.GetOutput().GetNumberOfPoints() == 2


def test_particle_count_changes_without_ids(beam, tmp_path):
    """A .pvd series (ParaView's reader) whose frames lose a particle and carry no ParticleId."""
    from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
    g = rng(13)
    rest = inside_beam(g, 6)
    entries = []
    for f, count in enumerate([6, 6, 5]):
        points = vtkPoints()
        points.SetDataTypeToDouble()
        for p in rest[:count] + 0.1 * f:
            points.InsertNextPoint(*p)
        frame = vtkPolyData()
        frame.SetPoints(points)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(str(tmp_path / ("p_%d.vtp" % f)))
        writer.SetInputData(frame)
        writer.Write()
        entries.append((f, "p_%d.vtp" % f))
    mgm.write_pvd(str(tmp_path / "p.pvd"), entries)
    reader = vtkPVDReader()
    reader.SetFileName(str(tmp_path / "p.pvd"))
    chain = Chain(beam, reader)
    numpy.testing.assert_allclose(points_of(chain.at(1)), points_of(beam.GetOutput()) + 0.1, atol=1e-9)
    message = failed_update(chain, time=2)
    assert "no ParticleId array" in message and "from 6 at rest to 5" in message, message


def test_filter_count_above_the_flood_width(beam, tmp_path):
    chain = Chain(beam, particle_reader(good_motion(tmp_path)), k=2, count=3)
    message = failed_update(chain)
    assert "Count is 3" in message and "MaximumNumberOfParticles" in message, message


def test_motion_map_without_a_mapping(beam, tmp_path):
    motion = mgm.vtkMGMMotionMap()
    motion.SetInputConnection(beam.GetOutputPort())
    reader = particle_reader(good_motion(tmp_path))
    motion.SetSourceConnection(reader.GetOutputPort())
    errors = Errors(motion)
    assert not motion.Update()
    assert "connect the output of MGM Filter" in errors.text(), errors.text()


def test_motion_map_refuses_a_mapping_on_volumes(beam, tmp_path):
    chain = Chain(beam, particle_reader(good_motion(tmp_path)))
    chain.flood.SetNodeDimension(3)
    chain.flood.SetArcDimension(2)
    message = failed_update(chain)
    assert "the mapping is on volumes" in message and "NodeDimension 0" in message, message


def test_a_frame_missing_particles(beam, tmp_path):
    g = rng(14)
    rest = inside_beam(g, 5)
    path = tmp_path / "gap.csv"
    with open(path, "w") as out:
        out.write("time,id,x,y,z\n")
        for t in range(3):
            for i in range(5):
                if not (t == 1 and i == 2):  # particle 2 is missing at t = 1
                    out.write("%d,%d,%r,%r,%r\n" % ((t, i) + tuple(rest[i] + 0.1 * t)))
    chain = Chain(beam, particle_reader(path))
    message = failed_update(chain, time=1)
    assert "particle 2" in message and "missing from this frame" in message, message
    numpy.testing.assert_allclose(points_of(chain.at(2)), points_of(beam.GetOutput()) + 0.2, atol=1e-12)


def test_times_outside_the_motion_show_its_first_and_last_frames(beam, tmp_path):
    chain = Chain(beam, particle_reader(good_motion(tmp_path)))
    numpy.testing.assert_array_equal(points_of(chain.at(-10.0)), points_of(beam.GetOutput()))
    numpy.testing.assert_allclose(points_of(chain.at(99.0)), points_of(beam.GetOutput()) + 0.1, atol=1e-12)
    chain.motion.SetReferenceToPrevious()
    numpy.testing.assert_allclose(points_of(chain.at(99.0)), points_of(beam.GetOutput()) + 0.1, atol=1e-12)


def test_a_table_on_the_particle_port_names_the_particle_reader(beam):
    """ParaView's CSV reader gives a vtkTable: the stage says to use the MGM Particle Reader."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkTable
    table = vtkTable()
    column = vtkDoubleArray()
    column.SetName("x")
    column.InsertNextValue(1.0)
    table.AddColumn(column)
    particles = producer(table)
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(beam.GetOutputPort())
    flood.SetSourceConnection(particles.GetOutputPort())
    errors = Errors(flood)
    flood.Update()
    assert "are a vtkTable" in errors.text() and "MGM Particle Reader" in errors.text(), errors.text()
    assert flood.GetOutput().GetNumberOfPoints() == 0


def test_particles_far_outside_the_mesh_are_reported(beam):
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    g = rng(12)
    positions = numpy.vstack([inside_beam(g, 5), [[40.0, 0.0, 0.0]]])
    points = vtkPoints()
    for p in positions:
        points.InsertNextPoint(*p)
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    particles = producer(cloud)
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(beam.GetOutputPort())
    flood.SetSourceConnection(particles.GetOutputPort())
    warnings = []

    @calldata_type(VTK_STRING)
    def on_warning(_o, _e, message):
        warnings.append(message)

    flood.AddObserver("WarningEvent", on_warning)
    flood.Update()
    text = "".join(warnings)
    assert "1 of 6 particles lie outside the mesh's bounds" in text and "id 5 at (40" in text, text
    assert flood.GetOutput().GetNumberOfPoints() > 0
    warnings.clear()
    points.SetPoint(5, 5.0, 0.0, 0.0)
    points.Modified()
    flood.Update()
    assert "outside the mesh" not in "".join(warnings)


def test_the_none_choice_of_paraview_array_lists_is_no_array():
    """ParaView's array lists offer "(none)": the setters take it as the empty name."""
    import mgm
    stages = [(mgm.vtkMGMFilter(), "InfluenceArrayName"), (mgm.vtkMGMFlood(), "ArcWeightArrayName"),
              (mgm.vtkMGMFlood(), "NodeWeightArrayName"), (mgm.vtkMGMMotionMap(), "ShapeMatchingWeightArrayName")]
    for stage, name in stages:
        getattr(stage, "Set" + name)("(none)")
        assert getattr(stage, "Get" + name)() == "", name
        getattr(stage, "Set" + name)("omega")
        assert getattr(stage, "Get" + name)() == "omega", name
