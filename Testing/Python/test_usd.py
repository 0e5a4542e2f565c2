# SPDX-License-Identifier: GPL-3.0-or-later
"""The animation handed to Blender: mgm.write_usd writes the torn bar's skin (UVs, caps)
and the torn mesh itself as USD stages, and Blender (bpy, Blender as a Python module, in
the Blender venv) opens them as File > Import does. Blender must see what MGM made: the
frame range; at rest, at the tear and at the end, the vertex count, each vertex's position
(to float precision), each face corner's vertex and UVs; and as many loose pieces as MGM
has fragments, the caps and crack faces joined to their fragment's surface."""
import os
import re
import subprocess

import numpy
from mgm_testing import points_of
from test_skin import box_surface, skin_of, two_halves
from vtkmodules.util import numpy_support
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter

import mgm

BLENDER = os.environ.get("MGM_BLENDER_PYTHON", os.path.expanduser("~/.cache/mgm/blender-venv/bin/python"))
OPEN_IN_BLENDER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Blender", "open_in_blender.py")


def blender_sees(stage, frames, directory):
    """What Blender imports from `stage`, at each frame of `frames` (open_in_blender.py)."""
    report = os.path.join(str(directory), os.path.basename(str(stage)) + ".npz")
    result = subprocess.run([BLENDER, OPEN_IN_BLENDER, str(stage), report] + [str(f) for f in frames],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, "Blender could not open %s:\n%s" % (stage, result.stderr[-3000:])
    return numpy.load(report)


def polygons_of(polydata):
    """The polygons' corners, face after face, and each face's corner count."""
    polys = polydata.GetPolys()
    offsets = numpy_support.vtk_to_numpy(polys.GetOffsetsArray()).astype(numpy.int64)
    return numpy_support.vtk_to_numpy(polys.GetConnectivityArray()).astype(numpy.int64), numpy.diff(offsets)


def fragments_of(tear):
    return int(tear.GetOutput().GetCellData().GetArray("MGM_Fragment").GetRange()[1]) + 1


def test_blender_plays_the_torn_skin_as_mgm_made_it(tmp_path):
    grid, chain, tear, left, right, times = two_halves(frames=4)
    surface = box_surface(grid, subdivisions=3)
    skin = skin_of(tear, surface)
    stage = tmp_path / "bar-skin.usdc"
    assert mgm.write_usd(skin, str(stage), times=times) == str(stage)
    frames = [1, 2, len(times)]  # at rest, the first torn frame, the last
    seen = blender_sees(stage, frames, tmp_path)
    assert list(seen["frame_range"]) == [1, len(times)]
    assert "crack" in list(seen["materials"]) and "skin" in list(seen["materials"])
    for frame in frames:
        assert skin.UpdateTimeStep(times[frame - 1])
        out = skin.GetOutput()
        # MGM's skin as USD holds it: a cap's copy of a rim point is that point
        stands_for = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("MGM_SkinPointId"))
        own = stands_for == numpy.arange(len(stands_for))
        points = points_of(out)
        numpy.testing.assert_array_equal(points[stands_for], points)  # (a copy is where its point is)
        corners, counts = polygons_of(out)
        welded = (numpy.cumsum(own) - 1)[stands_for[corners]]
        uvs = numpy_support.vtk_to_numpy(out.GetPointData().GetTCoords())[corners]
        caps = int(numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_SkinMaterial")).sum())
        print("frame %d (t = %g): MGM %d vertices (%d with caps' copies), %d faces (%d caps), %d fragments; "
              "Blender %d vertices, %d faces, %d loose pieces" % (
                  frame, times[frame - 1], own.sum(), len(own), len(counts), caps, fragments_of(tear),
                  len(seen["points_%d" % frame]), seen["faces_%d" % frame], seen["parts_%d" % frame]))
        assert seen["points_%d" % frame].shape == (own.sum(), 3), "another vertex count"
        numpy.testing.assert_allclose(seen["points_%d" % frame], points[own], rtol=0, atol=1e-5)
        assert int(seen["faces_%d" % frame]) == len(counts)
        numpy.testing.assert_array_equal(seen["corners_%d" % frame], welded)
        numpy.testing.assert_allclose(seen["uvs_%d" % frame], uvs, rtol=0, atol=1e-6)
        assert int(seen["parts_%d" % frame]) == fragments_of(tear)
        # the caps in their own colour, frame by frame (Blender reads displayColor each frame)
        material = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_SkinMaterial"))
        orange = seen["face_colours_%d" % frame][:, 2] < 0.3
        numpy.testing.assert_array_equal(orange, material == 1)
        assert (frame == 1) == (caps == 0) and fragments_of(tear) == (1 if frame == 1 else 2)


def test_blender_plays_the_torn_mesh_by_its_fragments_surfaces(tmp_path):
    """Without a skin, the mesh's frames go by their outer surfaces: the crack faces join the
    surface of their fragment (their own material), as many loose pieces as fragments."""
    grid, chain, tear, left, right, times = two_halves(frames=3)
    stage = tmp_path / "bar.usda"
    mgm.write_usd(tear, str(stage), times=times)
    frames = [1, len(times)]
    seen = blender_sees(stage, frames, tmp_path)
    assert list(seen["frame_range"]) == [1, len(times)]
    for frame in frames:
        assert tear.UpdateTimeStep(times[frame - 1])
        outer = vtkDataSetSurfaceFilter()
        outer.SetInputData(tear.GetOutput())
        outer.Update()
        print("frame %d: MGM %d fragments, its surfaces %d points; Blender %d vertices, %d loose pieces" % (
            frame, fragments_of(tear), outer.GetOutput().GetNumberOfPoints(), len(seen["points_%d" % frame]),
            seen["parts_%d" % frame]))
        assert len(seen["points_%d" % frame]) == outer.GetOutput().GetNumberOfPoints()
        assert int(seen["parts_%d" % frame]) == fragments_of(tear)
    text = open(stage).read()
    crack = text[text.index('def GeomSubset "crack"'):]
    assert re.search(r"\d+: \[\d", crack[crack.index("indices.timeSamples"):]), "no crack faces"


def test_a_series_converts_from_the_command_line_and_bad_input_is_a_message(tmp_path):
    grid, chain, tear, left, right, times = two_halves(frames=2)
    series = mgm.write_time_series(skin_of(tear, box_surface(grid)), str(tmp_path / "bar-skin.pvd"), times)[-1]
    from mgm import usd
    assert usd.main([series, str(tmp_path / "bar-skin.usda")]) == 0
    assert 'def Mesh "bar_skin"' in open(tmp_path / "bar-skin.usda").read()
    (tmp_path / "broken.pvd").write_text("<VTKFile><Collection></Collection></VTKFile>")
    try:
        usd.convert(str(tmp_path / "broken.pvd"), str(tmp_path / "broken.usdc"))
        raise AssertionError("a series without frames was converted")
    except RuntimeError as error:
        assert "lists no DataSet" in str(error), str(error)
