# SPDX-License-Identifier: GPL-3.0-or-later
"""Hostile files and settings, each ending in a clear message and an empty output, or in
the correct result: files that are no regular files (a FIFO with no writer, a device, the
process's own memory in procfs), an allocation past the process's memory cap, mass networks
with repeated links, coincident masses in contact, CRLF / CR / byte-order-mark line ends,
CSV values that are no finite decimal numbers and rows with more fields than columns,
non-finite overrides of MGM Mapping, kernel shapes that make the weights meaningless, tear
thresholds that tear the mesh at rest, quadratic cells given to the tear, and a mesh with a
NaN point shaping the built-in model. The cases that used to hang or abort run in a child
process with a time limit (test_hostile_input.isolated)."""
import math
import os

import numpy
import pytest
from mgm_testing import Errors, data_file, particle_reader, points_of, producer, read_mesh
from test_hostile_input import isolated, watched_update
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_QUADRATIC_TETRA, VTK_TETRA, vtkUnstructuredGrid

import mgm
from meshes import mesh_of

NAN, INF = float("nan"), float("inf")
NETWORK = "mass 0 0 0 1 fixed\nmass 1 0 0 1\nmass 2 0 0 1\nlink 0 1 10 0.1\nlink 1 2 10 0.1\n"


def read_network(path):
    source = mgm.vtkMGMMassInteractionSource()
    source.SetNetworkFileName(str(path))
    return source, watched_update(source)


def read_csv(path):
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(str(path))
    return reader, watched_update(reader)


# ---- files that are no regular files --------------------------------------------------

@pytest.mark.parametrize("reader", ["csv", "network"])
@pytest.mark.parametrize("kind", ["fifo", "device", "procfs memory"])
def test_files_that_are_not_regular_are_refused_without_hanging(tmp_path, reader, kind):
    path = {"fifo": str(tmp_path / "fifo"), "device": "/dev/zero", "procfs memory": "/proc/self/mem"}[kind]
    if kind == "fifo":
        os.mkfifo(path)
    out = isolated("""
        source = mgm.vtkMGMParticleReader() if %r == "csv" else mgm.vtkMGMMassInteractionSource()
        (source.SetFileName if %r == "csv" else source.SetNetworkFileName)(%r)
        source.Update()
        print("points", source.GetOutput().GetNumberOfPoints() if source.GetOutput() else 0)
    """ % (reader, reader, path), seconds=30)
    assert "points 0" in out, out
    expected = "cannot read" if kind == "procfs memory" else "not a regular file"
    assert expected in out and ("Input/output error" in out or kind != "procfs memory"), out


def test_an_allocation_past_the_process_cap_is_a_message():
    """The memory limit raised past what the process may take: the failed allocation becomes
    a message, not an abort."""
    if "libasan" in os.environ.get("LD_PRELOAD", ""):
        # AddressSanitizer's operator new reports and aborts where it would fail: no
        # std::bad_alloc to turn into a message (the default preset runs this check)
        pytest.skip("under AddressSanitizer a failed operator new aborts instead of throwing")
    os.environ["MGM_MEMORY_LIMIT_MIB"] = "1000000"
    os.environ["MGM_WORK_LIMIT"] = "1e15"
    try:
        out = isolated("""
            source = mgm.vtkMGMMassInteractionSource()
            source.SetScenarioToPullApart()
            source.SetLatticeSpacing(0.02)
            source.Update()
            print("points", source.GetOutput().GetNumberOfPoints())
        """, seconds=60, memory_gib=2)
    finally:
        del os.environ["MGM_MEMORY_LIMIT_MIB"], os.environ["MGM_WORK_LIMIT"]
    assert "out of memory" in out and "points 0" in out, out


# ---- mass networks ---------------------------------------------------------------------

@pytest.mark.parametrize("ends", ["crlf", "cr", "bom+crlf", "bom+lf"])
def test_network_files_with_crlf_cr_or_a_byte_order_mark_read_as_lf(tmp_path, ends):
    lf = tmp_path / "lf.txt"
    lf.write_bytes(NETWORK.encode())
    text = NETWORK.replace("\n", "\r\n" if "crlf" in ends else "\r" if ends == "cr" else "\n").encode()
    other = tmp_path / "other.txt"
    other.write_bytes((b"\xef\xbb\xbf" if "bom" in ends else b"") + text)
    (a, told_a), (b, told_b) = read_network(lf), read_network(other)
    assert not told_a and not told_b, told_a + told_b
    assert a.GetOutput().GetNumberOfPoints() == 3
    numpy.testing.assert_array_equal(points_of(a.GetOutput()), points_of(b.GetOutput()))


def test_a_crlf_network_file_names_its_bad_line():
    path = "/tmp/mgm-crlf-bad-line.txt"
    with open(path, "wb") as f:
        f.write(b"mass 0 0 0 1\r\nmass 1 0 0 1\r\nlink 0 1 10\r\n")
    _, told = read_network(path)
    assert ":3: expected 'link A B" in told, told


def test_repeated_links_are_refused_in_linear_time(tmp_path):
    path = tmp_path / "links.txt"
    path.write_text(NETWORK + "link 1 0 10 0.1\n" * 10000)
    out = isolated("""
        import time
        source = mgm.vtkMGMMassInteractionSource()
        source.SetNetworkFileName(%r)
        start = time.time()
        source.Update()
        print("seconds %%.3f points %%d" %% (time.time() - start, source.GetOutput().GetNumberOfPoints()))
    """ % str(path), seconds=30)
    assert "links 0 and 2 both join masses 0 and 1" in out and "points 0" in out, out
    assert float(out.split("seconds ")[1].split()[0]) < 2.0, out


def test_coincident_masses_in_contact_are_counted_in_the_work_limit(tmp_path):
    path = tmp_path / "heap.txt"
    path.write_text("mass 0 0 0 1\n" * 10000 + "contact 0.1 100\n")
    source, told = read_network(path)
    assert "touching pairs" in told and "MGM_WORK_LIMIT" in told and source.GetOutput().GetNumberOfPoints() == 0, told


def test_a_nan_point_in_the_mesh_that_shapes_the_model_is_refused():
    mesh = read_mesh("beam.vtu")
    mesh.Update()
    grid = vtkUnstructuredGrid()
    grid.DeepCopy(mesh.GetOutput())
    points = vtkPoints()
    points.DeepCopy(grid.GetPoints())
    points.SetPoint(3, NAN, 0.0, 0.0)
    grid.SetPoints(points)
    source = mgm.vtkMGMMassInteractionSource()
    source.SetInputData(grid)
    told = watched_update(source)
    assert "mesh point 3 has a non-finite position" in told and source.GetOutput().GetNumberOfPoints() == 0, told


# ---- CSV motions ----------------------------------------------------------------------

@pytest.mark.parametrize("rows,expected", [
    ("time,id,x,y,z\n0,0,0,0,0\n0,1,nan,0,0\n", "the x field 'nan' is not finite"),
    ("time,id,x,y,z\n0,0,0,0,0\n0,1,0,-inf,0\n", "the y field '-inf' is not finite"),
    ("time,id,x,y,z\n0,0,0,0,0\n0,1,0,0,1e200\n", "the z field '1e200' is beyond 1e+150"),
    ("time,id,x,y,z\n0,0,0,0,0\n0,1,0x10,0,0\n", "the x field '0x10' is not a number"),
    ("time,id,x,y,z\n0,0,0,0,0,\n0,1,1,0,0,\n", "the row ends with a separator"),
    ("0,0,0,0,0,7\n0,1,1,0,0,7\n", "without a header the rows are time, id, x, y, z"),
    ("time,id,x,y,z,speed\n0,0,0,0,0,1,9\n", "the row has 7 fields, the header 6"),
])
def test_csv_values_that_are_no_finite_decimals_and_extra_fields_are_refused(tmp_path, rows, expected):
    path = tmp_path / "motion.csv"
    path.write_text(rows)
    reader, told = read_csv(path)
    assert expected in told and reader.GetOutput().GetNumberOfPoints() == 0, told


def test_csv_with_named_extra_columns_still_reads(tmp_path):
    path = tmp_path / "motion.csv"
    path.write_text("time,id,x,y,z,speed\n0,0,0,0,0,1\n0,1,1,0,0,2\n")
    reader, told = read_csv(path)
    assert not told and reader.GetOutput().GetNumberOfPoints() == 2, told


# ---- settings ---------------------------------------------------------------------------

def mapping(**settings):
    mesh, particles = read_mesh("beam.vtu"), particle_reader(data_file("beam-motion.csv"))
    m = mgm.vtkMGMMapping()
    m.SetInputConnection(0, mesh.GetOutputPort())
    m.SetInputConnection(1, particles.GetOutputPort())
    for name, value in settings.items():
        getattr(m, "Set" + name)(*value) if isinstance(value, tuple) else getattr(m, "Set" + name)(value)
    m.keep = (mesh, particles)
    return m


@pytest.mark.parametrize("name,value,named", [
    ("Interval", (0.0, NAN), "Interval[1] is nan"), ("Interval", (INF, 1.0), "Interval[0] is inf"),
    ("Beta", NAN, "Beta is nan"), ("ElongationThreshold", NAN, "ElongationThreshold is nan"),
    ("CompressionThreshold", NAN, "CompressionThreshold is nan")])
def test_non_finite_mapping_overrides_are_refused_by_name(name, value, named):
    m = mapping(**{name: value})
    told = watched_update(m, time=1.0)
    assert named in told and m.GetOutput().GetNumberOfPoints() == 0, told


@pytest.mark.parametrize("shape", [0.0, -3.0, 1e299])
@pytest.mark.parametrize("method", [2, 4])  # weighted mean, RBF
def test_a_kernel_shape_that_makes_the_weights_meaningless_is_refused(shape, method):
    kernel = mgm.vtkMGMGaussianKernel()
    kernel.SetShapeParameter(shape)
    m = mapping(Method=method, Kernel=kernel)
    told = watched_update(m, time=1.0)
    assert "the kernel's ShapeParameter" in told and m.GetOutput().GetNumberOfPoints() == 0, told


@pytest.mark.parametrize("threshold", [0.5, 0.999])
def test_an_elongation_threshold_below_1_is_refused(threshold):
    m = mapping(Tear=True, ElongationThreshold=threshold)
    told = watched_update(m, time=1.0)
    assert "ElongationThreshold is %g" % threshold in told and "tears the mesh at rest" in told, told
    assert mapping(Tear=True, ElongationThreshold=0.0).UpdateTimeStep(1.0), "0 turns elongation off"


def test_an_unknown_preset_of_100k_characters_is_quoted_in_a_short_message():
    m = mapping(Preset="X" * 100000)
    told = watched_update(m, time=1.0)
    assert "no preset named" in told and len(told) < 1500, len(told)


def quadratic_tetrahedra():
    """The box of 6 tetrahedra per cube, each made quadratic (mid-edge nodes added)."""
    linear = mesh_of(VTK_TETRA, (4, 1, 1))
    points = [linear.GetPoint(i) for i in range(linear.GetNumberOfPoints())]
    grid, mids = vtkUnstructuredGrid(), {}
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    for c in range(linear.GetNumberOfCells()):
        ids = [linear.GetCell(c).GetPointId(k) for k in range(4)]
        extra = []
        for a, b in ((0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)):
            key = tuple(sorted((ids[a], ids[b])))
            if key not in mids:
                mids[key] = pts.InsertNextPoint([(points[ids[a]][k] + points[ids[b]][k]) / 2 for k in range(3)])
            extra.append(mids[key])
        grid.InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids + extra)
    grid.SetPoints(pts)
    return grid


def test_quadratic_cells_are_refused_by_the_tear_with_what_to_do():
    from mgm_testing import Chain, Motion, tear_of
    grid = quadratic_tetrahedra()
    rest = numpy.array([[0.5, 0.5, 0.5], [1.5, 0.5, 0.5], [2.5, 0.5, 0.5], [3.5, 0.5, 0.5]])
    moved = rest + numpy.outer(rest[:, 0] > 2, [3.0, 0, 0])
    motion = Motion([0.0, 1.0], [rest, moved])
    mesh = producer(grid)
    chain = Chain(mesh, motion, k=1)
    assert chain.motion.UpdateTimeStep(1.0), "the mapping itself takes quadratic cells"
    tear = tear_of(chain, motion, ElongationThreshold=1.2)
    told = watched_update(tear, time=1.0)
    assert "QuadraticTetra" in told and "linear cells only" in told and "Tessellate" in told, told


@pytest.mark.parametrize("settings", [dict(Method=4, MaximumNumberOfParticles=1),
                                      dict(FilterMode=2, Count=10 ** 9)])
def test_mapping_combinations_that_can_run_do_run(settings):
    """RBF with one particle per vertex (each cluster keeps its constant term), a Count past
    the particles (capped): results, not the executive's failure."""
    m = mapping(**settings)
    told = watched_update(m, time=1.0)
    assert not told and m.GetOutput().GetNumberOfPoints() == 550, told
