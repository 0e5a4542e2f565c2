# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkMGMSkin (ParaView's MGM Skin): a render surface bound at rest to the mapped mesh's
cells and carried by them, against independent computations: under an affine motion of
the mesh the skin is the affine map of the rest skin (normals by the inverse transpose)
to 1e-12; when torn fragments translate, each skin vertex translates with its own
fragment; each binding kind and orphan mode; a surface in the wrong place; the bindings
are computed once; every array of the surface is kept bit for bit."""
import numpy
import pytest
from meshes import mesh_of
from mgm_testing import Chain, Errors, Motion, point_array, points_of, producer, rng, tear_of
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, VTK_POLYHEDRON, VTK_TETRA, VTK_WEDGE, vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals, vtkTriangleFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
from vtkmodules.vtkFiltersTexture import vtkTextureMapToCylinder

import mgm


def box_surface(grid, subdivisions=2, push=0.0, normals=True):
    """The mesh's outer surface, triangulated, subdivided, pushed `push` outward (a skin a
    little outside the volume), with texture coordinates and normals."""
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(grid)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(surface.GetOutputPort())
    finer = vtkLinearSubdivisionFilter()
    finer.SetInputConnection(triangles.GetOutputPort())
    finer.SetNumberOfSubdivisions(subdivisions)
    shade = vtkPolyDataNormals()
    shade.SetInputConnection(finer.GetOutputPort())
    shade.SplittingOff()
    shade.ComputeCellNormalsOff()
    textured = vtkTextureMapToCylinder()
    textured.SetInputConnection(shade.GetOutputPort())
    textured.PreventSeamOff()
    textured.Update()
    result = vtkPolyData()
    result.DeepCopy(textured.GetOutput())
    if push:
        n = numpy_support.vtk_to_numpy(result.GetPointData().GetNormals())
        moved = points_of(result) + push * n
        result.GetPoints().SetData(numpy_support.numpy_to_vtk(moved, deep=1))
    if not normals:
        result.GetPointData().SetNormals(None)
    return result


def skin_of(mapped, surface, **settings):
    skin = mgm.vtkMGMSkin()
    skin.SetInputConnection(0, mapped.GetOutputPort())
    skin.surface_producer = producer(surface)  # (a port does not keep its algorithm alive)
    skin.SetSurfaceConnection(skin.surface_producer.GetOutputPort())
    for name, value in settings.items():
        getattr(skin, "Set" + name)(value)
    return skin


def affine_scene(cell_type, seed):
    """A box of cells moved by a seeded affine map through the barycentric preset (which
    reproduces it exactly): the grid, the chain and the map."""
    generator = rng(seed)
    grid = mesh_of(cell_type, (6, 4, 3))
    lattice = numpy.array([(x, y, z) for x in numpy.arange(0.5, 6, 1.2) for y in numpy.arange(0.5, 4, 1.2)
                           for z in numpy.arange(0.5, 3, 1.2)])
    rest = lattice + generator.uniform(-0.2, 0.2, lattice.shape)
    a = numpy.eye(3) + generator.uniform(-0.3, 0.3, (3, 3))
    b = generator.uniform(-2, 2, 3)
    motion = Motion([0.0, 1.0], [rest, rest @ a.T + b])
    chain = Chain(producer(grid), motion)
    chain.motion_source = motion
    mgm.apply_preset(next(p.name for p in mgm.presets() if "ACF07" in p.name), chain.flood, chain.filter,
                     chain.motion, None)
    return grid, chain, a, b


@pytest.mark.parametrize("cell_type", [VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_POLYHEDRON])
def test_under_an_affine_motion_the_skin_is_the_affine_map_of_the_rest_skin(cell_type):
    grid, chain, a, b = affine_scene(cell_type, 2801)
    surface = box_surface(grid, push=0.05)  # every vertex a little outside: projected
    inner = box_surface(grid)  # on the boundary: inside
    for skin_surface in (surface, inner):
        skin = skin_of(chain.motion, skin_surface, SearchRadius=0.2)
        assert skin.UpdateTimeStep(1.0)
        out = skin.GetOutput()
        expected = points_of(skin_surface) @ a.T + b
        error = numpy.abs(points_of(out) - expected).max()
        normals = numpy_support.vtk_to_numpy(skin_surface.GetPointData().GetNormals()) @ numpy.linalg.inv(a)
        normals /= numpy.linalg.norm(normals, axis=1)[:, None]
        normal_error = numpy.abs(numpy_support.vtk_to_numpy(out.GetPointData().GetNormals()) - normals).max()
        print("cell type %d: %d vertices (%d inside, %d projected): position error %.2g, normal error %.2g" % (
            cell_type, out.GetNumberOfPoints(), skin.GetNumberOfInside(), skin.GetNumberOfProjected(), error,
            normal_error))
        assert error < 1e-12 and normal_error < 1e-12


def test_a_frame_the_user_holds_is_kept_and_an_unheld_one_is_written_again_in_place():
    """A frame allocates nothing when nothing but the filter holds the last one; the points
    and normals a user (or a downstream filter) holds are never overwritten."""
    grid, chain, a, b = affine_scene(VTK_TETRA, 2802)
    surface = box_surface(grid)
    skin = skin_of(chain.motion, surface, SearchRadius=0.2)
    assert skin.UpdateTimeStep(0.0)
    held, held_normals = skin.GetOutput().GetPoints().GetData(), skin.GetOutput().GetPointData().GetNormals()
    at_rest = numpy_support.vtk_to_numpy(held).copy()
    normals_at_rest = numpy_support.vtk_to_numpy(held_normals).copy()
    assert skin.UpdateTimeStep(1.0)
    moved = skin.GetOutput().GetPoints().GetData()
    assert moved.__this__ != held.__this__
    numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(held), at_rest)
    numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(held_normals), normals_at_rest)
    numpy.testing.assert_allclose(numpy_support.vtk_to_numpy(moved), points_of(surface) @ a.T + b, atol=1e-12)
    address = moved.__this__
    del held, held_normals, moved
    assert skin.UpdateTimeStep(0.0)
    again = skin.GetOutput().GetPoints().GetData()
    assert again.__this__ == address, "a new array for a frame nobody held"
    numpy.testing.assert_allclose(numpy_support.vtk_to_numpy(again), points_of(surface), atol=1e-12)


def test_the_binding_kinds_and_the_orphan_modes():
    grid, chain, a, b = affine_scene(VTK_TETRA, 2802)
    points = numpy.array([[3.0, 2.0, 1.5],     # inside
                          [3.0, 2.0, 3.1],     # 0.1 above the top: projected (radius 0.5)
                          [3.0, 2.0, 13.0]])   # 10 above: an orphan
    surface = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_support.numpy_to_vtk(points, deep=1))
    surface.SetPoints(vtk_points)
    triangle = vtkCellArray()
    triangle.InsertNextCell(3, [0, 1, 2])
    surface.SetPolys(triangle)
    for mode in ("NearestCell", "Static", "Error"):
        skin = skin_of(chain.motion, surface, SearchRadius=0.5)
        getattr(skin, "SetOrphansTo" + mode)()
        errors = Errors(skin)
        skin.UpdateTimeStep(1.0)
        if mode == "Error":
            assert "1 surface point(s) lie farther than 0.5" in errors.text() and "point 2" in errors.text(), errors.text()
            assert skin.GetOutput().GetNumberOfPoints() == 0
            continue
        out = skin.GetOutput()
        kinds = list(point_array(out, "MGM_SkinBinding"))
        assert kinds == [0, 1, 2], kinds
        assert (skin.GetNumberOfInside(), skin.GetNumberOfProjected(), skin.GetNumberOfOrphans()) == (1, 1, 1)
        moved = points_of(out)
        numpy.testing.assert_allclose(moved[:2], points[:2] @ a.T + b, atol=1e-12)
        if mode == "Static":
            numpy.testing.assert_array_equal(moved[2], points[2])
        else:
            numpy.testing.assert_allclose(moved[2], points[2] @ a.T + b, atol=1e-11)  # the offset, carried


def test_a_surface_entirely_outside_the_mesh_is_refused_with_what_to_do():
    grid, chain, _, _ = affine_scene(VTK_TETRA, 2803)
    far = box_surface(grid)
    far.GetPoints().SetData(numpy_support.numpy_to_vtk(points_of(far) + [100.0, 0, 0], deep=1))
    skin = skin_of(chain.motion, far)
    errors = Errors(skin)
    skin.UpdateTimeStep(1.0)
    assert "lies entirely outside the mesh" in errors.text() and "units and place" in errors.text(), errors.text()
    assert skin.GetOutput().GetNumberOfPoints() == 0


def two_halves(frames=3):
    """A bar of 8 x 2 x 2 cubes of tetrahedra, one particle per cube along its axis; the
    left half translates by L t, the right half by R t: the bar tears in two between them."""
    grid = mesh_of(VTK_TETRA, (8, 2, 2))
    rest = numpy.array([[x + 0.5, 1.0, 1.0] for x in range(8)])
    left, right = numpy.array([-1.0, 0.2, 0.0]), numpy.array([2.0, 0.0, -0.3])
    times = [float(t) for t in range(frames)]
    motion = Motion(times, [rest + numpy.where(rest[:, :1] < 4, left * t, right * t) for t in times])
    chain = Chain(producer(grid), motion, k=1)
    chain.motion_source = motion
    return grid, chain, tear_of(chain, motion, ElongationThreshold=1.2), left, right, times


def test_torn_fragments_carry_their_own_skin_rigidly():
    grid, chain, tear, left, right, times = two_halves()
    surface = box_surface(grid, subdivisions=3)
    skin = skin_of(tear, surface)
    rest = points_of(surface)
    for t in times:
        assert skin.UpdateTimeStep(t)
        moved = points_of(skin.GetOutput())[:len(rest)] - rest  # (the cut's points follow)
        on_left = numpy.abs(moved - left * t).max(axis=1) < 1e-12
        on_right = numpy.abs(moved - right * t).max(axis=1) < 1e-12
        fragments = int(tear.GetOutput().GetCellData().GetArray("MGM_Fragment").GetRange()[1]) + 1
        print("t = %g: %d fragments; of %d skin vertices %d follow the left half, %d the right" % (
            t, fragments, len(rest), on_left.sum(), on_right.sum()))
        assert (on_left | on_right).all(), "a skin vertex follows neither fragment"
        if t > 0:
            assert fragments == 2 and on_left.sum() > 1000 and on_right.sum() > 1000
            # each vertex follows the side its rest position is on (the crack is the plane x = 4)
            assert on_left[rest[:, 0] < 4 - 1e-9].all() and on_right[rest[:, 0] > 4 + 1e-9].all()
    assert skin.GetNumberOfBindings() == 1, "bound again while the rest inputs stayed the same"


def test_every_array_of_the_surface_is_kept_and_the_binding_is_made_once():
    grid, chain, a, b = affine_scene(VTK_TETRA, 2804)
    surface = box_surface(grid)
    skin = skin_of(chain.motion, surface)
    for t in (0.0, 1.0, 0.0, 1.0):
        assert skin.UpdateTimeStep(t)
    out = skin.GetOutput()
    coordinates = surface.GetPointData().GetTCoords()
    numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(out.GetPointData().GetTCoords()),
                                     numpy_support.vtk_to_numpy(coordinates))
    assert out.GetNumberOfPolys() == surface.GetNumberOfPolys()
    assert skin.GetNumberOfBindings() == 1


def test_the_skin_is_the_same_with_any_number_of_threads():
    grid, chain, _, _ = affine_scene(VTK_TETRA, 2805)
    surface = box_surface(grid, subdivisions=4, push=0.02)
    results = []
    for threads in (1, 2, 4):
        skin = skin_of(chain.motion, surface, NumberOfThreads=threads)
        assert skin.UpdateTimeStep(1.0)
        results.append(points_of(skin.GetOutput()))
    for other in results[1:]:
        numpy.testing.assert_array_equal(results[0], other)


def merged_edges(polydata):
    """Each edge of the polygons, by the positions of its ends (copies at one place are one
    point): the polygons that use it."""
    points = points_of(polydata)
    index = {}
    ids = [index.setdefault(tuple(p), len(index)) for p in points]
    edges, polygons = {}, []
    cells = polydata.GetPolys()
    cells.InitTraversal()
    from vtkmodules.vtkCommonCore import vtkIdList
    corners = vtkIdList()
    while cells.GetNextCell(corners):
        polygon = [corners.GetId(k) for k in range(corners.GetNumberOfIds())]
        polygons.append(polygon)
        for k in range(len(polygon)):
            a, b = ids[polygon[k]], ids[polygon[(k + 1) % len(polygon)]]
            edges.setdefault((min(a, b), max(a, b)), []).append(len(polygons) - 1)
    return edges, polygons, ids


def area(polydata):
    from vtkmodules.vtkFiltersCore import vtkMassProperties, vtkTriangleFilter
    triangles = vtkTriangleFilter()
    triangles.SetInputData(polydata)
    mass = vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    return mass.GetSurfaceArea()


def test_the_torn_beam_skin_breaks_into_closed_capped_surfaces():
    """The bar pulled in two, its skin subdivided to more than 20k triangles with UVs: as
    many closed skins as fragments (every edge shared by exactly two polygons, copies at one
    place merged), no polygon across the crack, the uncut polygons' UVs bit for bit, the cut
    skin's area at rest the input's to 1e-9, caps marked MGM_SkinMaterial = 1."""
    from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkPolyDataConnectivityFilter
    grid, chain, tear, left, right, times = two_halves()
    surface = box_surface(grid, subdivisions=4)
    assert surface.GetNumberOfPolys() >= 20000
    skin = skin_of(tear, surface)
    assert skin.UpdateTimeStep(0.0)
    rest_cut = skin.GetOutput()
    assert rest_cut.GetNumberOfPolys() == surface.GetNumberOfPolys(), "cut at rest, before any tear"
    assert skin.UpdateTimeStep(times[-1])
    out = vtkPolyData()
    out.DeepCopy(skin.GetOutput())
    fragments = int(tear.GetOutput().GetCellData().GetArray("MGM_Fragment").GetRange()[1]) + 1
    edges, polygons, ids = merged_edges(out)
    shared = [len(users) for users in edges.values()]
    clean = vtkCleanPolyData()
    clean.SetInputData(out)
    clean.SetTolerance(0.0)
    regions = vtkPolyDataConnectivityFilter()
    regions.SetInputConnection(clean.GetOutputPort())
    regions.SetExtractionModeToAllRegions()
    regions.Update()
    material = numpy.asarray(numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_SkinMaterial")))
    print("%d triangles of skin -> %d polygons (%d caps), %d closed surfaces for %d fragments, edges used "
          "%s times" % (surface.GetNumberOfPolys(), len(polygons), int(material.sum()),
                        regions.GetNumberOfExtractedRegions(), fragments, sorted(set(shared))))
    assert fragments == 2 and regions.GetNumberOfExtractedRegions() == fragments
    # MGM_SkinPointId: each cap's copy of a rim point names that point, which stands for
    # itself and is where its copy is; the skin's own points stand for themselves
    stands_for = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("MGM_SkinPointId"))
    copies = numpy.flatnonzero(stands_for != numpy.arange(len(stands_for)))
    assert len(copies) > 0 and (copies >= surface.GetNumberOfPoints()).all()
    assert (stands_for[stands_for] == stands_for).all()
    numpy.testing.assert_array_equal(points_of(out)[stands_for], points_of(out))
    assert (material[numpy.isin(numpy.arange(len(polygons)), [i for i, p in enumerate(polygons)
                                                              if numpy.isin(p, copies).any()])] == 1).all()
    assert set(shared) == {2}, "an edge not shared by exactly two polygons"
    assert skin.GetNumberOfSpanningPolygons() == 0
    # no polygon spans the crack: every corner moves with the same half (told by its motion
    # from the step before; the cut does not change after the tear)
    later = points_of(out)
    assert skin.UpdateTimeStep(times[-2])
    earlier = points_of(skin.GetOutput())
    assert len(earlier) == len(later)
    step = later - earlier
    side = numpy.where(numpy.abs(step - left).max(axis=1) < 1e-12, 0,
                       numpy.where(numpy.abs(step - right).max(axis=1) < 1e-12, 1, -1))
    assert (side >= 0).all(), "a skin point follows neither half"
    assert all(len(set(side[p])) == 1 for p in polygons), "a polygon spans the crack"
    at_rest = later - numpy.where(side[:, None] == 0, left, right) * times[-1]
    # the uncut polygons' UVs, bit for bit, and the area at rest
    uv_in = numpy_support.vtk_to_numpy(surface.GetPointData().GetTCoords())
    uv_out = numpy_support.vtk_to_numpy(out.GetPointData().GetTCoords())
    n = surface.GetNumberOfPoints()
    numpy.testing.assert_array_equal(uv_out[:n], uv_in)
    skin_only = vtkPolyData()
    skin_only.DeepCopy(out)
    skin_only.GetPoints().SetData(numpy_support.numpy_to_vtk(at_rest, deep=1))
    keep = vtkCellArray()
    for p, m in zip(polygons, material):
        if m == 0:
            keep.InsertNextCell(len(p), p)
    skin_only.SetPolys(keep)
    relative = abs(area(skin_only) - area(surface)) / area(surface)
    print("cut skin's area at rest / the input's - 1: %.2g" % relative)
    assert relative < 1e-9


def test_scrubbing_gives_the_same_skin_every_time():
    """Forward, back to the start, a jump to the end: the torn skin of a time is the same
    bits each time (the tear replays its steps; the skin follows its cells)."""
    grid, chain, tear, left, right, times = two_halves(frames=4)
    skin = skin_of(tear, box_surface(grid, subdivisions=2))
    seen = {}
    for t in times + times[::-1] + [times[-1], times[0], times[2]]:
        assert skin.UpdateTimeStep(t)
        out = skin.GetOutput()
        frame = (points_of(out).tobytes(), out.GetNumberOfPolys())
        assert seen.setdefault(t, frame) == frame, "another skin at t = %g" % t
    assert skin.GetNumberOfBindings() == 1


def test_mgm_mapping_gives_the_skin_as_its_second_output():
    """MGM Mapping with a surface on port 2: output 1 is the skin MGM Skin gives on its
    output 0, bit for bit; without one, output 1 is empty."""
    grid, chain, tear, left, right, times = two_halves()
    surface = box_surface(grid, subdivisions=2)
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(0, chain.mesh.GetOutputPort())
    mapping.SetInputConnection(1, chain.motion_source.GetOutputPort())
    mapping.SetPreset("MHHR07")
    assert mapping.UpdateTimeStep(times[-1])
    assert mapping.GetOutputDataObject(1).GetNumberOfPoints() == 0
    source = producer(surface)
    mapping.SetSurfaceConnection(source.GetOutputPort())
    assert mapping.UpdateTimeStep(times[-1])
    from_mapping = mapping.GetOutputDataObject(1)
    alone = skin_of(mapping, surface)
    assert alone.UpdateTimeStep(times[-1])
    assert from_mapping.GetNumberOfPoints() > surface.GetNumberOfPoints()  # cut: the beam tore
    numpy.testing.assert_array_equal(points_of(from_mapping), points_of(alone.GetOutput()))


def skinned_mapping(grid, chain, source=None):
    """MGM Mapping (MHHR07) of the two halves with the bar's subdivided surface as its skin:
    the mapping and the surface's producer."""
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(0, chain.mesh.GetOutputPort())
    mapping.SetInputConnection(1, chain.motion_source.GetOutputPort())
    source = source or producer(box_surface(grid, subdivisions=2))
    mapping.SetSurfaceConnection(source.GetOutputPort())
    mapping.SetPreset("MHHR07")
    return mapping, source


def test_mgm_mapping_shows_the_crack_faces_inside_the_skin_when_asked():
    """ShowInnerCracks on MGM Mapping's skin stage: the skin gains the tear's crack faces
    (MGM Tear's output 1, which MGM Mapping connects), where the mesh has them, marked as caps
    are; off, the skin is as before."""
    grid, chain, tear, left, right, times = two_halves()
    mapping, source = skinned_mapping(grid, chain)
    assert mapping.UpdateTimeStep(times[-1])
    plain = vtkPolyData()
    plain.DeepCopy(mapping.GetOutputDataObject(1))
    mapping.GetSkinStage().ShowInnerCracksOn()
    assert mapping.UpdateTimeStep(times[-1])
    shown = mapping.GetOutputDataObject(1)
    fragments = mapping.GetTearStage().GetOutputDataObject(1)
    crack = numpy_support.vtk_to_numpy(fragments.GetCellData().GetArray("MGM_CrackFace")) == 1
    material = numpy_support.vtk_to_numpy(shown.GetCellData().GetArray("MGM_SkinMaterial"))
    print("%d skin polygons, %d with the %d crack faces shown" % (plain.GetNumberOfPolys(), shown.GetNumberOfPolys(),
                                                                crack.sum()))
    assert crack.sum() > 0 and shown.GetNumberOfPolys() == plain.GetNumberOfPolys() + crack.sum()
    numpy.testing.assert_array_equal(points_of(shown)[:plain.GetNumberOfPoints()], points_of(plain))
    assert (material[plain.GetNumberOfPolys():] == 1).all()
    crack_points = points_of(fragments)[numpy.unique(numpy.concatenate(
        [[fragments.GetCell(int(c)).GetPointId(i) for i in range(fragments.GetCell(int(c)).GetNumberOfPoints())]
         for c in numpy.flatnonzero(crack)]))]
    numpy.testing.assert_array_equal(numpy.unique(points_of(shown)[plain.GetNumberOfPoints():], axis=0),
                                     numpy.unique(crack_points, axis=0))


def test_the_binding_reports_its_progress():
    """Binding a skin to tetrahedra: at least 10 steps of progress between 0 and 1, never
    going back (the nearest points and the tetrahedra that hold them, block by block)."""
    grid, chain, a, b = affine_scene(VTK_TETRA, 2805)
    skin = skin_of(chain.motion, box_surface(grid, subdivisions=3), SearchRadius=0.2)
    seen = []
    skin.AddObserver("ProgressEvent", lambda algorithm, _: seen.append(algorithm.GetProgress()))
    assert skin.UpdateTimeStep(1.0)
    steps = [p for p in seen if 0 < p < 1]
    print("binding %d vertices: %d progress steps" % (skin.GetOutput().GetNumberOfPoints(), len(set(steps))))
    assert len(set(steps)) >= 10 and steps == sorted(steps)


def test_mgm_mappings_skin_asked_for_alone_is_the_skin_at_the_time_asked():
    """A view that shows only MGM Mapping's skin (output 1) asks for a time on that output:
    the skin is the one of that time (as when the mesh, output 0, is asked for), not the
    first step's."""
    from vtkmodules.vtkFiltersCore import vtkPassThrough
    grid, chain, tear, left, right, times = two_halves()
    mapping, source = skinned_mapping(grid, chain)
    shown = vtkPassThrough()
    shown.SetInputConnection(mapping.GetOutputPort(1))
    assert shown.UpdateTimeStep(times[-1])
    alone = vtkPolyData()
    alone.DeepCopy(shown.GetOutput())
    reference, _ = skinned_mapping(grid, chain, source)
    assert reference.UpdateTimeStep(times[-1])
    expected = reference.GetOutputDataObject(1)
    assert alone.GetNumberOfPolys() == expected.GetNumberOfPolys() > source.GetOutputDataObject(0).GetNumberOfPolys()
    numpy.testing.assert_array_equal(points_of(alone), points_of(expected))
