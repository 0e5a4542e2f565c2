# SPDX-License-Identifier: GPL-3.0-or-later
"""Image baselines of MGM pipelines, rendered headlessly (OSMesa), and a proof that the
comparison fails on a visibly different image."""
import os

import numpy
from mgm_testing import Chain, data_file, particle_reader, points_of, read_mesh, write_motion_csv
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter
from mgm_images import BASELINES, assert_matches_baseline, compare, render

ELEPHANT_VIEW = ["--array", "MGM_Displacement", "--range", "0", "0.3", "--up", "y", "--zoom", "0.7",
                 "--size", "400", "300"]


def write(grid, path):
    """A .vtu (or, for polygons, .vtp) file of a dataset, for the renderer."""
    writer = vtkXMLPolyDataWriter() if grid.IsA("vtkPolyData") else vtkXMLUnstructuredGridWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(grid)
    assert writer.Write()
    return str(path)


def elephant_frame(tmp_path, frame):
    chain = Chain(read_mesh("elephant.vtu"), particle_reader(data_file("elephant-motion.csv")), k=4)
    times = [0.04 * f for f in range(60)]
    return write(chain.at(times[frame]), tmp_path / ("elephant_%02d.vtu" % frame))


def test_elephant_direct_mapping(tmp_path):
    """The demo at frame 30: the direct mapping moves blocks of vertices with their particle."""
    png = render(elephant_frame(tmp_path, 30), tmp_path / "elephant_direct_mapping.png", *ELEPHANT_VIEW)
    assert_matches_baseline(png, "elephant_direct_mapping", tmp_path)


def test_beam_bent_by_five_particles(tmp_path):
    """Five particles along the hexahedral beam rise on a parabola; colour = MGM_Cluster."""
    rest = numpy.array([[1.0 + 2.0 * i, 0.0, 0.0] for i in range(5)])
    bent = rest + numpy.array([[0.0, 0.0, 0.12 * (x - 5.0) ** 2 - 3.0] for x in rest[:, 0]])
    csv = write_motion_csv(tmp_path / "bend.csv", [0, 1], range(5), [rest, bent])
    chain = Chain(read_mesh("beam.vtu"), particle_reader(csv), k=2)
    png = render(write(chain.at(1), tmp_path / "beam.vtu"), tmp_path / "beam_direct_mapping.png",
                 "--array", "MGM_Cluster", "--range", "0", "4", "--edges", "--view", "front",
                 "--elevation", "10", "--size", "400", "300", "--zoom", "1.3")
    assert_matches_baseline(png, "beam_direct_mapping", tmp_path)


def test_a_visibly_different_image_fails(tmp_path):
    """The rest shape (frame 0) against the baseline of frame 30 must not pass."""
    png = render(elephant_frame(tmp_path, 0), tmp_path / "rest.png", *ELEPHANT_VIEW)
    status, output = compare(png, os.path.join(BASELINES, "elephant_direct_mapping.png"), diff=tmp_path / "d.png")
    assert status == 1 and "FAIL" in output, output
    assert os.path.getsize(tmp_path / "d.png") > 0
    small = render(elephant_frame(tmp_path, 30), tmp_path / "small.png", *(ELEPHANT_VIEW[:-2] + ["200", "150"]))
    status, output = compare(small, os.path.join(BASELINES, "elephant_direct_mapping.png"))
    assert status == 1 and "is 200x150" in output, output


def test_a_still_shows_the_time_it_is_given(tmp_path):
    """--show-time --time T labels a still (a contact sheet's panels are files without a
    time): the label is drawn, and another time draws another one."""
    frame = elephant_frame(tmp_path, 30)
    pngs = [render(frame, tmp_path / ("t%d.png" % k), *(ELEPHANT_VIEW + extra)) for k, extra in enumerate(
        [[], ["--show-time", "--time", "1.2"], ["--show-time", "--time", "2.4"]])]
    for a, b in ((0, 1), (1, 2)):
        status, output = compare(pngs[a], pngs[b], threshold=0.0)
        assert status == 1, "the time label did not change the image: " + output


def test_weight_field_of_one_particle(tmp_path):
    """Figure 3: the smoothly varying topological weight of one particle before filtering."""
    import mgm
    mesh = read_mesh("elephant.vtu")  # a port does not keep its algorithm alive
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(mesh.GetOutputPort())
    particles = particle_reader(data_file("elephant-motion.csv"))
    flood.SetSourceConnection(particles.GetOutputPort())
    flood.SetMetricToHybrid()
    flood.SetMaximumNumberOfParticles(2)
    flood.SetWeightParticleId(0)  # in a front foot: its influence climbs to the trunk
    flood.Update()
    weight = flood.GetOutput().GetPointData().GetArray("MGM_ParticleWeight")
    assert weight.GetRange()[0] >= 0.0  # the elephant is connected: every vertex is reached
    png = render(write(flood.GetOutput(), tmp_path / "weight.vtu"), tmp_path / "particle_weight_field.png",
                 "--array", "MGM_ParticleWeight", "--range", "0", "1.05", "--up", "y", "--zoom", "0.7",
                 "--size", "400", "300")
    assert_matches_baseline(png, "particle_weight_field", tmp_path)


def twisted_dragon():
    """The dragon and a 40-particle motion of the built-in model (40 samples inside the
    dragon, twisted): the motion of Figures 7 and 8."""
    import mgm
    dragon = read_mesh("dragon.vtu")
    model = mgm.vtkMGMMassInteractionSource()
    model.SetInputConnection(dragon.GetOutputPort())
    model.SetNetworkToSampled()
    model.SetNumberOfSamples(40)
    model.SetNumberOfNeighbors(6)
    model.SetScenarioToTwist()
    return dragon, model, mgm.time_steps(model)[40]


def test_figure_3_coefficients_and_weight_fields(tmp_path):
    """Figure 3 as two contact sheets on the tetrahedral elephant with seven particles
    (spread over it), topological flood, at least one particle per vertex (Nearest): the
    association for two sets of coefficients (Influence: all 1; then 0.35 on particle 2,
    whose area grows, and 2 on particle 6, whose area shrinks), and the weight fields of
    two particles before filtering (MGM_ParticleWeight: edges from the particle's root)."""
    import mgm
    from mgm_testing import particle_set, points_of, producer
    mesh = read_mesh("elephant.vtu")
    points = points_of(mesh.GetOutput())
    chosen = [0]  # farthest-point sampling of the mesh's points: spread, deterministic
    for _ in range(6):
        d = numpy.min(numpy.linalg.norm(points[:, None] - points[chosen][None], axis=2), axis=1)
        chosen.append(int(numpy.argmax(d)))
    particles = particle_set(points[chosen], influence=[1.0] * 7)
    other = numpy_support.numpy_to_vtk(numpy.array([1, 1, 0.35, 1, 1, 1, 2.0]), deep=1)
    other.SetName("InfluenceB")
    particles.GetPointData().AddArray(other)
    source = producer(particles)
    view = ["--up", "y", "--view", "side", "--azimuth", "35"]

    def association(name, label):
        def configure(flood, filter, motion, tear):
            flood.SetMetricToTopological()
            flood.SetMaximumNumberOfParticles(7)
            filter.SetModeToNearest()
            filter.SetInfluenceArrayName(name)
        return label, configure

    png = mgm.contact_sheet(mesh, source, [association("Influence", "coefficients all 1"),
                                           association("InfluenceB", "0.35 on particle 2, 2 on particle 6")],
                            str(tmp_path / "figure_3_association.png"), columns=2, array="MGM_ParticleIds",
                            title="Figure 3: the association for two sets of coefficients", size=(400, 300),
                            workdir=tmp_path, render_options=view + ["--categorical"])
    areas = [numpy.bincount(numpy_support.vtk_to_numpy(read_mesh(str(tmp_path / ("panel_%02d.vtu" % k))).GetOutput()
                                                       .GetPointData().GetArray("MGM_ParticleIds")), minlength=7)
             for k in range(2)]
    assert areas[1][2] > areas[0][2] and areas[1][6] < areas[0][6], areas
    assert_matches_baseline(png, "figure_3_association", tmp_path)

    def weights(particle):
        def configure(flood, filter, motion, tear):
            flood.SetMetricToTopological()
            flood.SetMaximumNumberOfParticles(7)
            flood.SetWeightParticleId(particle)
        return "weight field of particle %d" % particle, configure

    png = mgm.contact_sheet(mesh, source, [weights(1), weights(4)], str(tmp_path / "figure_3_weights.png"),
                            columns=2, array="MGM_ParticleWeight", size=(400, 300), workdir=tmp_path,
                            title="Figure 3: the weight fields of two particles, before filtering",
                            render_options=view)
    for k in range(2):
        field = numpy_support.vtk_to_numpy(read_mesh(str(tmp_path / ("panel_%02d.vtu" % k))).GetOutput()
                                           .GetPointData().GetArray("MGM_ParticleWeight"))
        assert field.min() == 0 and numpy.all(field == numpy.round(field))  # unit arcs from the root
    assert_matches_baseline(png, "figure_3_weights", tmp_path)


def test_figure_7_six_mappings_of_one_motion(tmp_path):
    """Figure 7 as a contact sheet: the physical model (the particles), the geometrical
    model (the rest mesh), then one frame of one motion under the six settings of the
    figure (presets Fig7-*): topological flood keeping at least 10 (left) or 24 (right)
    particles; rows: RBF Gaussian, RBF thin-plate spline, mean. Labelled, one camera,
    one colour bar."""
    import mgm
    dragon, model, frame = twisted_dragon()
    settings = [("physical model (40 particles)", model), ("geometrical model", dragon)] + [
        p.name for p in mgm.presets() if p.name.startswith("Fig7")]
    png = mgm.contact_sheet(dragon, model, settings, str(tmp_path / "figure_7.png"), time=frame, columns=2,
                            title="Figure 7: one motion, six mappings", size=(360, 270),
                            render_options=["--up", "y", "--view", "side"])
    assert_matches_baseline(png, "figure_7", tmp_path)


def test_figure_8_three_motion_mappings_of_one_frame(tmp_path):
    """Figure 8 as a contact sheet: the last frame of the motion of Figure 7 (the head turned
    a quarter turn) under the presets Fig8-*, a detail of the head: a narrow Gaussian RBF
    makes wrinkles where the particles are sparse, localised shape matching (the 4
    nearest) makes clusters (facets), a thin-plate spline makes it smooth."""
    import mgm
    dragon, model, _ = twisted_dragon()
    settings = [("physical model (its particles)", model)] + [p.name for p in mgm.presets() if p.name.startswith("Fig8")]
    png = mgm.contact_sheet(dragon, model, settings, str(tmp_path / "figure_8.png"), time=mgm.time_steps(model)[-1],
                            columns=2, title="Figure 8: one frame, three motion mappings (the head)",
                            size=(360, 270),
                            render_options=["--up", "y", "--view", "side", "--detail", "-40", "20", "-10", "60",
                                            "-1000", "-927"])
    assert_matches_baseline(png, "figure_8", tmp_path)


def fragments_of(out):
    return numpy.bincount(numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MGM_Fragment")))


def test_figure_9_three_thresholds_on_one_tearing_motion(tmp_path):
    """Figure 9 as a contact sheet: the hexahedral beam pulled apart (the built-in model),
    torn where pairs of particles stretch past 1.05, 1.1 and 1.3 times their rest distance:
    shredded, torn in a few pieces, broken once. Colour = MGM_Fragment."""
    import mgm
    beam = read_mesh("beam.vtu")
    model = mgm.vtkMGMMassInteractionSource()
    model.SetScenarioToPullApart()
    model.SetLatticeSpacing(1.0)

    def threshold(value):
        def configure(flood, filter, motion, tear):
            flood.SetMaximumNumberOfParticles(4)
            tear.SetBrokenLinkEvents(False)
            tear.SetElongationThreshold(value)
        return "elongation > %g" % value, configure

    png = mgm.contact_sheet(beam, model, [threshold(1.05), threshold(1.1), threshold(1.3)],
                            str(tmp_path / "figure_9.png"), columns=3, array="MGM_Fragment", workdir=tmp_path,
                            title="Figure 9: three tearing thresholds, one motion", size=(400, 300),
                            render_options=["--range", "0", "12", "--edges", "--view", "front", "--elevation", "25",
                                            "--azimuth", "20"])
    pieces = [len(fragments_of(read_mesh(str(tmp_path / ("panel_%02d.vtu" % k))).GetOutput())) for k in range(3)]
    assert pieces[0] > pieces[1] > pieces[2] >= 2, pieces
    assert_matches_baseline(png, "figure_9", tmp_path)


def test_torn_beam_skin_with_its_caps(tmp_path):
    """MGM Skin on the bar pulled in two: the beam's subdivided surface, cut along the crack,
    each half a closed surface whose cap (MGM_SkinMaterial = 1) has its own colour."""
    from test_skin import box_surface, skin_of, two_halves
    grid, chain, tear, left, right, times = two_halves()
    skin = skin_of(tear, box_surface(grid, subdivisions=2))
    assert skin.UpdateTimeStep(times[-1])
    png = render(write(skin.GetOutput(), tmp_path / "skin.vtp"), tmp_path / "skin_torn_beam.png",
                 "--array", "MGM_SkinMaterial", "--categorical", "--edges", "--view", "front",
                 "--azimuth", "-35", "--elevation", "20", "--size", "640", "360", "--zoom", "0.65",
                 "--title", "MGM Skin, torn: the caps in orange")
    assert_matches_baseline(png, "skin_torn_beam", tmp_path)


def test_elephant_skin_with_a_checker_texture(tmp_path):
    """MGM Skin on the demo: CGAL's elephant.off, once Loop-subdivided (finer than its
    tetrahedral mesh), with spherical texture coordinates shown as a checker, carried by
    the demo motion at frame 30: the checker follows the bent trunk and legs."""
    import math
    import mgm
    from mgm_data import read_cgal_surface
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
    from vtkmodules.vtkFiltersTexture import vtkTextureMapToSphere
    from mgm_testing import producer
    surface = read_cgal_surface("elephant.off")
    triangles = vtkTriangleFilter()
    triangles.SetInputData(surface)
    finer = vtkLoopSubdivisionFilter()
    finer.SetInputConnection(triangles.GetOutputPort())
    finer.SetNumberOfSubdivisions(1)
    textured = vtkTextureMapToSphere()
    textured.SetInputConnection(finer.GetOutputPort())
    textured.PreventSeamOff()
    textured.Update()
    asset = textured.GetOutput()
    uv = numpy_support.vtk_to_numpy(asset.GetPointData().GetTCoords())
    checker = numpy_support.numpy_to_vtk(((numpy.floor(12 * uv[:, 0]) + numpy.floor(12 * uv[:, 1])) % 2).astype(float),
                                         deep=1)
    checker.SetName("checker")
    asset.GetPointData().AddArray(checker)
    chain = Chain(read_mesh("elephant.vtu"), particle_reader(data_file("elephant-motion.csv")), k=4,
                  count=4, method="WeightedMean")  # the demo's smooth mapping
    skin = mgm.vtkMGMSkin()
    skin.SetInputConnection(0, chain.motion.GetOutputPort())
    asset_source = producer(asset)
    skin.SetSurfaceConnection(asset_source.GetOutputPort())
    assert skin.UpdateTimeStep(0.04 * 30)
    out = skin.GetOutput()
    assert out.GetNumberOfPoints() == asset.GetNumberOfPoints() > 10000
    print("elephant skin: %d vertices (%d inside, %d projected, %d orphans)" % (
        out.GetNumberOfPoints(), skin.GetNumberOfInside(), skin.GetNumberOfProjected(), skin.GetNumberOfOrphans()))
    png = render(write(out, tmp_path / "elephant_skin.vtp"), tmp_path / "elephant_skin_checker.png",
                 "--array", "checker", "--range", "0", "1", "--up", "y", "--zoom", "0.75",
                 "--size", "480", "360", "--title", "MGM Skin: checker UVs, frame 30")
    assert_matches_baseline(png, "elephant_skin_checker", tmp_path)
    assert math.isfinite(points_of(out).sum())


def test_the_renderer_says_what_is_wrong_with_a_series(tmp_path):
    """The renderer's .pvd reader (fuzz.PVD's target): an empty file (what the fuzzer found
    first), no XML, a timestep that is no number or not finite, a DataSet without a file:
    a UsageError that says so, not a traceback."""
    import subprocess
    cases = {"empty.pvd": "", "text.pvd": "not xml", "time.pvd": '<V><C><DataSet timestep="x" file="a.vtp"/></C></V>',
             "nan.pvd": '<V><C><DataSet timestep="nan" file="a.vtp"/></C></V>', "file.pvd": '<V><DataSet/></V>',
             "none.pvd": "<V/>"}
    for name, text in cases.items():
        (tmp_path / name).write_text(text)
    script = ("import sys, glob; sys.path.insert(0, %r); import mgm_render\n"
              "for path in sorted(glob.glob(%r)):\n"
              "    try:\n        mgm_render.frame_files(path); print('NOT REFUSED', path)\n"
              "    except mgm_render.UsageError as e:\n        print('refused:', e)\n") % (
                  os.path.join(os.path.dirname(__file__), "..", "Render"), str(tmp_path / "*.pvd"))
    env = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkOSOpenGLRenderWindow")
    out = subprocess.run([os.environ["MGM_RENDER_PYTHON"], "-c", script], capture_output=True, text=True, env=env)
    assert out.returncode == 0 and "NOT REFUSED" not in out.stdout and out.stdout.count("refused:") == len(cases), (
        out.stdout + out.stderr)
