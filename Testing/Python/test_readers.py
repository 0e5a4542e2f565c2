# SPDX-License-Identifier: GPL-3.0-or-later
"""Motion input: the CSV reader and ParaView's .pvd reader as temporal particle sources."""
import numpy
from mgm_testing import Chain, inside_beam, nearest, particle_reader, point_array, points_of, rng, write_motion_csv
from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

import mgm


def test_csv_reader_frames(tmp_path):
    g = rng(21)
    frames = [inside_beam(g, 4) for _ in range(3)]
    reader = particle_reader(write_motion_csv(tmp_path / "m.csv", [0.0, 0.25, 0.5], [9, 4, 7, 1], frames))
    assert mgm.time_steps(reader) == [0.0, 0.25, 0.5]
    reader.UpdateTimeStep(0.25)
    out = reader.GetOutput()
    numpy.testing.assert_array_equal(point_array(out, "ParticleId"), [1, 4, 7, 9])  # sorted by id
    numpy.testing.assert_array_equal(points_of(out), frames[1][[3, 1, 2, 0]])
    assert out.GetNumberOfVerts() == 4
    assert out.GetInformation().Get(out.DATA_TIME_STEP()) == 0.25
    assert reader.CanReadFile(str(tmp_path / "m.csv")) == 1


def test_pvd_series_drives_the_chain(beam, tmp_path):
    """A .pvd series of .vtp (ParaView's vtkPVDReader) with ParticleId arrays."""
    from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
    g = rng(22)
    rest = inside_beam(g, 7)
    frames = [rest, rest + g.normal(scale=0.2, size=rest.shape)]
    entries = []
    for f, frame in enumerate(frames):
        points, ids = vtkPoints(), vtkIdTypeArray()
        points.SetDataTypeToDouble()
        ids.SetName("ParticleId")
        for i in g.permutation(7) if f else range(7):  # another order at frame 1
            points.InsertNextPoint(*frame[i])
            ids.InsertNextValue(int(i))
        poly = vtkPolyData()
        poly.SetPoints(points)
        poly.GetPointData().AddArray(ids)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(str(tmp_path / ("f%d.vtp" % f)))
        writer.SetInputData(poly)
        writer.Write()
        entries.append((0.1 * f, "f%d.vtp" % f))
    mgm.write_pvd(str(tmp_path / "motion.pvd"), entries)
    reader = vtkPVDReader()
    reader.SetFileName(str(tmp_path / "motion.pvd"))
    chain = Chain(beam, reader)
    base = points_of(beam.GetOutput())
    order, _ = nearest(base, rest, 1)
    numpy.testing.assert_allclose(points_of(chain.at(0.1)), base + (frames[1] - rest)[order[:, 0]], atol=1e-12)


def test_series_writer_round_trip(beam, tmp_path):
    g = rng(23)
    rest = inside_beam(g, 5)
    csv = write_motion_csv(tmp_path / "m.csv", [0, 1, 2], range(5), [rest, rest + 1, rest + 2])
    chain = Chain(beam, particle_reader(csv))
    files = mgm.write_time_series(chain.motion, str(tmp_path / "out" / "beam.pvd"))
    assert len(files) == 4 and files[-1].endswith("beam.pvd")
    from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
    reader = vtkPVDReader()
    reader.SetFileName(files[-1])
    reader.UpdateInformation()
    reader.UpdateTimeStep(2)
    numpy.testing.assert_allclose(points_of(reader.GetOutputDataObject(0)), points_of(beam.GetOutput()) + 2, atol=1e-12)
