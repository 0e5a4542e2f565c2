# SPDX-License-Identifier: GPL-3.0-or-later
"""Figures 10 and 11 of the paper from motions of the built-in model: the dragon dropped
and broken in pieces, the elephant cracked inside. Each checks the fracture's quality
(fragments, volumes, stretched cells, dihedral angles) from the cells' faces, prints it,
and compares the labelled contact sheet with its baseline."""
import numpy
from fracture_quality import (edge_stretch, fragment_volumes, network_pieces, split_cells,
                              worst_dihedral_angle)
from mgm_images import assert_matches_baseline, render
from mgm_testing import producer, read_mesh
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality


def write(polydata, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(polydata)
    assert writer.Write()
    return str(path)


def face_corners(polydata, cells):
    """The faces `cells` of `polydata`, each as the sorted tuple of its corners' positions."""
    points = numpy_support.vtk_to_numpy(polydata.GetPoints().GetData())
    ids = vtkIdList()
    faces = []
    for c in cells:
        polydata.GetCellPoints(int(c), ids)
        faces.append(tuple(sorted(tuple(points[ids.GetId(i)]) for i in range(ids.GetNumberOfIds()))))
    return sorted(faces)


def standing(name):
    """A mesh of Data/ whose up (y) is turned to z, the floor's normal."""
    turn = vtkTransform()
    turn.RotateX(90)
    mesh = vtkTransformFilter()
    mesh.SetTransform(turn)
    mesh.reader = read_mesh(name)  # a port does not keep its algorithm alive
    mesh.SetInputConnection(mesh.reader.GetOutputPort())
    mesh.Update()
    return mesh


def panels_of(mapping, times, shown):
    """(label, a copy of the fragments' surfaces) at each frame of `shown` (frame: label),
    in time order, and the torn mesh at the last."""
    panels = []
    for frame, label in sorted(shown.items()):
        assert mapping.UpdateTimeStep(times[frame])
        surface = vtkPolyData()
        surface.DeepCopy(mapping.GetTearStage().GetOutputDataObject(1))
        panels.append((label, surface))
    return panels, mapping.GetOutput()


def input_worst_dihedral(mesh):
    """The smallest dihedral angle of a tetrahedral mesh's cells (vtkMeshQuality), degrees."""
    quality = vtkMeshQuality()
    quality.SetInputData(mesh)
    quality.SetTetQualityMeasureToMinAngle()
    quality.Update()
    return quality.GetOutput().GetCellData().GetArray("Quality").GetRange()[0]


def report(name, out, mesh, spacing):
    """The fracture's measures, printed; returns (fragment volumes, stretch, dihedral)."""
    rest = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    volumes = fragment_volumes(out)
    stretch = edge_stretch(out, rest)
    split = split_cells(out)
    worst = worst_dihedral_angle(out, split) if len(split) else float("nan")
    print("%s: %d fragments, volumes %s (smallest %.3g, %.2f %% of the whole); %d cells split, "
          "their worst dihedral angle %.3g deg (the input mesh's: %.3g deg); cell edges stretched: "
          "median %.3f, 99.9 %% %.2f, max %.2f (lattice spacing %g)"
          % (name, len(volumes), ["%.4g" % v for v in volumes], volumes.min(), 100 * volumes.min() / volumes.sum(),
             len(split), worst, input_worst_dihedral(mesh), numpy.median(stretch), numpy.percentile(stretch, 99.9),
             stretch.max(), spacing))
    return volumes, stretch, worst


def test_figure_10_the_dragon_shatters(tmp_path):
    """Figure 10: the dragon stood on the floor, its lattice of masses (every 8 units) cut by
    the built-in model's Shatter scenario into 3 brittle pieces (seed 11) and dropped a
    quarter of its height. PKA05's mapping (distances inside the material, rigid shape
    matching), and whole pieces only (PartialCracks off): the face and the mane break off
    the body, clean, each moving rigidly with its particles. Colour = MGM_Fragment."""
    import mgm
    dragon = standing("dragon.vtu")
    model = mgm.vtkMGMMassInteractionSource()
    model.SetInputConnection(dragon.GetOutputPort())
    model.SetScenarioToShatter()
    model.SetNumberOfFragments(3)
    model.SetSeed(11)
    model.SetLatticeSpacing(8.0)
    model.SetStiffness(2000.0)
    model.SetDamping(2.0)
    model.SetTimeStep(0.002)
    model.SetStepsPerOutput(50)
    model.SetNumberOfOutputs(60)
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(0, dragon.GetOutputPort())
    mapping.SetInputConnection(1, model.GetOutputPort())
    mapping.SetPreset("PKA05")
    mapping.SetPartialCracks(0)
    times = mgm.time_steps(model)
    shown = {0: "t = 0 s: let go", 30: "t = 3.0 s: the face breaks off", 36: "t = 3.6 s: and the mane",
             59: "t = 5.9 s: the pieces fall apart"}
    panels, out = panels_of(mapping, times, shown)

    # the network broke in its 3 pieces; each fragment of the mesh follows one of them
    model.UpdateTimeStep(times[-1])
    piece = network_pieces(model.GetOutput())
    assert piece.max() + 1 == 3, "the network breaks in 3 pieces"
    fragment = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_Fragment"))
    ids = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("MGM_ParticleIds"))
    cells = numpy_support.vtk_to_numpy(out.GetCells().GetConnectivityArray())
    offsets = numpy_support.vtk_to_numpy(out.GetCells().GetOffsetsArray())
    index_of = {int(p): i for i, p in enumerate(numpy_support.vtk_to_numpy(
        model.GetOutput().GetPointData().GetArray("ParticleId")))}
    for f in range(fragment.max() + 1):
        points = numpy.unique(numpy.concatenate([cells[offsets[c]:offsets[c + 1]] for c in numpy.nonzero(fragment == f)[0]]))
        drivers = {piece[index_of[int(p)]] for p in ids[points].ravel() if p >= 0}
        assert len(drivers) == 1, "fragment %d is driven by %d pieces of the network" % (f, len(drivers))

    volumes, stretch, worst = report("Figure 10", out, dragon.GetOutput(), 8.0)
    assert len(volumes) == 3, "3 fragments, no slivers"
    assert volumes.min() > 0.1 * volumes.sum(), "each fragment a tenth of the dragon or more"
    assert numpy.percentile(stretch, 99.9) < 5.0 and stretch.max() < 10.0, "no spikes"
    assert worst > 0.0, "no flat or inverted split cell"
    moved = numpy_support.vtk_to_numpy(out.GetPoints().GetData())
    particles = numpy_support.vtk_to_numpy(model.GetOutput().GetPoints().GetData())
    assert (moved > particles.min(axis=0) - 16.0).all() and (moved < particles.max(axis=0) + 16.0).all(), \
        "every point within 2 spacings of the particles"

    png = mgm.contact_sheet(dragon, model, panels, str(tmp_path / "figure_10.png"), columns=4,
                            array="MGM_Fragment", size=(300, 300), workdir=tmp_path,
                            title="Figure 10: the dragon dropped breaks in three (Shatter, PKA05)",
                            render_options=["--range", "0", "2", "--categorical", "--up", "z", "--view", "side",
                                            "--elevation", "15"])
    assert_matches_baseline(png, "figure_10", tmp_path)


def cracked_core_network(mesh, path, divisions, pieces, seed):
    """The built-in model's lattice inside a mesh (`divisions` spacings across its largest
    side), written as a network file (MGMMassInteraction.h's format) whose core is
    brittle: the links between two of `pieces` seeded regions of the inner masses (those
    with all 26 neighbours) break past 1 %, the skin's never; gravity 0.1 (the elephant is
    1 unit tall: a hundredth of the dragon), a floor a quarter of its height below, and
    contact. Returns the spacing."""
    import mgm
    bounds = numpy.array(mesh.GetOutput().GetBounds())
    spacing = (bounds[1::2] - bounds[0::2]).max() / divisions
    lattice = mgm.vtkMGMMassInteractionSource()
    lattice.SetInputConnection(mesh.GetOutputPort())
    lattice.SetLatticeSpacing(spacing)
    lattice.Update()
    points = numpy_support.vtk_to_numpy(lattice.GetOutput().GetPoints().GetData()).astype(float)
    links = numpy_support.vtk_to_numpy(lattice.GetOutput().GetLines().GetConnectivityArray()).reshape(-1, 2)
    inner = numpy.bincount(links.ravel(), minlength=len(points)) >= 26
    print("cracked core: seed %d, %d masses, %d inner, %d regions" % (seed, len(points), inner.sum(), pieces))
    centres = points[numpy.random.default_rng(seed).choice(numpy.nonzero(inner)[0], pieces, replace=False)]
    region = numpy.argmin(((points[:, None] - centres[None]) ** 2).sum(axis=-1), axis=1)
    low, high = points[:, 2].min(), points[:, 2].max()
    with open(path, "w") as network:
        network.writelines("mass %r %r %r 1\n" % tuple(p) for p in points)
        network.writelines("link %d %d 2000 2 -1 %g\n" % (a, b, 0.01 if inner[a] and inner[b] and region[a] != region[b]
                                                          else 0.0) for a, b in links)
        network.write("gravity 0 0 -0.1\nfloor %r\ncontact %r 2000 2\n" % (low - 0.25 * (high - low), 0.9 * spacing))
    return spacing


def test_figure_11_the_elephant_cracks_inside(tmp_path):
    """Figure 11: the elephant stood on the floor, the built-in model's lattice inside it
    (every 1/20 of its height) with a brittle core (4 seeded regions whose shared links break
    past 1 %, the skin tough), dropped: its core cracks on the impact and its skin holds.
    PKA05's mapping with partial cracks (each broken link tears its pair's frontier): the
    cracks (red) stay inside the translucent surface; the mesh stays in one piece."""
    import mgm
    elephant = standing("elephant.vtu")
    network = str(tmp_path / "elephant-network.txt")
    spacing = cracked_core_network(elephant, network, 20, 4, 7)
    model = mgm.vtkMGMMassInteractionSource()
    model.SetNetworkFileName(network)
    model.SetTimeStep(0.002)
    model.SetStepsPerOutput(50)
    model.SetNumberOfOutputs(29)
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(0, elephant.GetOutputPort())
    mapping.SetInputConnection(1, model.GetOutputPort())
    mapping.SetPreset("PKA05")
    times = mgm.time_steps(model)
    shown = {18: "t = 1.8 s: falling", 24: "t = 2.4 s: the core cracks", 28: "t = 2.8 s: the skin holds"}
    panels, out = panels_of(mapping, times, shown)
    model.UpdateTimeStep(times[-1])
    broken = model.GetOutput().GetFieldData().GetArray("BrokenLinks")
    assert broken and broken.GetNumberOfTuples() > 10, "the impact breaks the core's links"

    surface = panels[-1][1]
    crack = numpy_support.vtk_to_numpy(surface.GetCellData().GetArray("MGM_CrackFace"))
    assert crack.sum() > 100, "crack faces inside"
    volumes, stretch, worst = report("Figure 11", out, elephant.GetOutput(), spacing)
    assert len(volumes) == 1, "the cracks stay inside: the elephant stays in one piece"
    # the skin: the boundary faces that are no crack cover the rest surface's area again
    outer = vtkPolyData()
    outer.DeepCopy(surface)
    area = numpy.array([outer.GetCell(c).ComputeArea() if hasattr(outer.GetCell(c), "ComputeArea") else 0.0
                        for c in range(outer.GetNumberOfCells())])
    rest_surface = vtkGeometryFilter()
    rest_surface.SetInputData(elephant.GetOutput())
    rest_surface.Update()
    rest_area = sum(rest_surface.GetOutput().GetCell(c).ComputeArea()
                    for c in range(rest_surface.GetOutput().GetNumberOfCells()))
    skin = area[crack == 0].sum()
    print("skin area %.4f, at rest %.4f" % (skin, rest_area))
    assert abs(skin / rest_area - 1.0) < 0.05, "the skin is whole: no crack reaches it"
    assert numpy.percentile(stretch, 99.9) < 5.0, "no spikes"
    # its own surface, skinned (MGM Skin): the cracks inside do not reach it, so it is carried
    # whole, with no cut and no cap
    skin = mgm.vtkMGMSkin()
    skin.SetInputConnection(0, mapping.GetOutputPort())
    skin_source = producer(rest_surface.GetOutput())
    skin.SetSurfaceConnection(skin_source.GetOutputPort())
    assert skin.UpdateTimeStep(times[-1])
    skinned = skin.GetOutput()
    caps = numpy_support.vtk_to_numpy(skinned.GetCellData().GetArray("MGM_SkinMaterial"))
    print("Figure 11 skinned: %d polygons of %d, %d caps, %d spanning" % (
        skinned.GetNumberOfPolys(), rest_surface.GetOutput().GetNumberOfPolys(), caps.sum(),
        skin.GetNumberOfSpanningPolygons()))
    assert skinned.GetNumberOfPolys() == rest_surface.GetOutput().GetNumberOfPolys() and caps.sum() == 0
    # ShowInnerCracks: the cracks inside join the skin: the crack faces of MGM Tear's
    # fragment surfaces (its output 1, both sides of each crack; one fragment here), as many
    # and where they are
    whole = skinned.GetNumberOfPolys()
    skin.ShowInnerCracksOn()
    assert not skin.UpdateTimeStep(times[-1]), "inner cracks shown without the crack faces"
    skin.SetCracksConnection(mapping.GetTearStage().GetOutputPort(1))
    assert skin.UpdateTimeStep(times[-1])
    shown = vtkPolyData()
    shown.DeepCopy(skin.GetOutput())
    material = numpy_support.vtk_to_numpy(shown.GetCellData().GetArray("MGM_SkinMaterial"))
    added = numpy.flatnonzero(material == 1)
    print("Figure 11 skinned, inner cracks shown: %d crack faces added (the tear's surfaces: %d crack faces)"
          % (len(added), crack.sum()))
    assert shown.GetNumberOfPolys() == whole + len(added)
    assert face_corners(shown, added) == face_corners(surface, numpy.flatnonzero(crack))
    numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(shown.GetPointData().GetArray("MGM_SkinPointId")),
                                     numpy.arange(shown.GetNumberOfPoints()))
    skinned_png = render(write(shown, tmp_path / "figure_11_skinned.vtp"), tmp_path / "figure_11_skinned.png",
                         "--cracks", "--opacity", "0.3", "--up", "z", "--view", "front",
                         "--zoom", "0.8", "--size", "640", "480", "--title", "Figure 11 skinned: cracks inside its own skin",
                         "--fxaa")
    assert_matches_baseline(skinned_png, "figure_11_skinned", tmp_path)

    png = mgm.contact_sheet(elephant, model, panels, str(tmp_path / "figure_11.png"), columns=3,
                            array="MGM_CrackFace", size=(300, 330), workdir=tmp_path,
                            title="Figure 11: internal fractures (a dropped elephant, brittle core)",
                            render_options=["--cracks", "--opacity", "0.25", "--up", "z", "--view", "front"])
    assert_matches_baseline(png, "figure_11", tmp_path)
