# SPDX-License-Identifier: GPL-3.0-or-later
"""The presets of Table 1 and Figures 7-8 (vtkMGMPresets, mgm.apply_preset): each row's
defining property on seeded random motions of a tetrahedral box, against numpy."""
import numpy
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import VTK_TETRA

import mgm
from meshes import mesh_of
from mgm_testing import Motion, point_array, points_of, producer, rng

TABLE_1 = {  # tag: Table 1's flood / filtering / motion / events
    "MKN04": ("geometrical", "distance based", "shape matching", False),
    "PKA05": ("topological", "distance based", "shape matching", True),
    "MHTG05": ("topological", "particles within volumes", "shape matching", False),
    "MHHR07": ("geometrical", "one particle per vertex", "direct", True),
    "RJ07": ("geometrical", "distance based", "shape matching", True),
    "ACF07": ("geometrical", "keep 4 non-planar", "barycentric", True),
    "SOG08": ("geometrical", "distance based", "shape matching", True),
    "AOW08": ("topological", "keep at least 4 non-planar", "shape matching", False),
}
RADIUS = {"MKN04": 2.0, "PKA05": 2.5, "RJ07": 1.75, "SOG08": 2.5}  # in particle spacings
SHAPE_MATCHING = ["MKN04", "PKA05", "MHTG05", "RJ07", "SOG08", "AOW08", "Fig8-ShapeMatching-Clusters"]
RBF = ["Fig7-AtLeast10-GaussianRBF", "Fig7-AtLeast24-GaussianRBF", "Fig7-AtLeast10-SplineRBF",
       "Fig7-AtLeast24-SplineRBF", "Fig8-GaussianRBF-Wrinkles", "Fig8-SplineRBF-Smooth"]


def full_name(tag):
    return next(p.name for p in mgm.presets() if tag in p.name)


class Scene:
    """A tetrahedral box of 6 x 4 x 3 cubes, particles on a jittered lattice inside, and
    a motion of two frames: rest, then `moved` (a function of the rest positions)."""

    def __init__(self, preset, generator, moved, scale=1.0):
        self.grid = mesh_of(VTK_TETRA, (6, 4, 3))
        if scale != 1.0:  # the same box in other units
            scaled = points_of(self.grid) * scale
            self.grid.GetPoints().SetData(numpy_support.numpy_to_vtk(scaled, deep=1))
        lattice = numpy.array([(x, y, z) for x in numpy.arange(0.5, 6, 1.2) for y in numpy.arange(0.5, 4, 1.2)
                               for z in numpy.arange(0.5, 3, 1.2)])
        self.rest = (lattice + generator.uniform(-0.2, 0.2, lattice.shape)) * scale
        self.moved = moved(self.rest)
        self.mesh, self.motion_source = producer(self.grid), Motion([0.0, 1.0], [self.rest, self.moved])
        mesh_port, port = self.mesh.GetOutputPort(), self.motion_source.GetOutputPort()
        self.flood, self.filter = mgm.vtkMGMFlood(), mgm.vtkMGMFilter()
        self.motion, self.tear = mgm.vtkMGMMotionMap(), mgm.vtkMGMTear()
        self.flood.SetInputConnection(mesh_port)
        for previous, stage in [(self.flood, self.filter), (self.filter, self.motion), (self.motion, self.tear)]:
            stage.SetInputConnection(previous.GetOutputPort())
        for stage in (self.flood, self.filter, self.motion, self.tear):
            stage.SetSourceConnection(port)
        mgm.apply_preset(preset, self.flood, self.filter, self.motion, self.tear)

    def moved_mesh(self):
        assert self.motion.UpdateTimeStep(1.0)
        return points_of(self.motion.GetOutput())

    def association(self):
        self.filter.Update()
        return point_array(self.filter.GetOutput(), "MGM_ParticleIds").reshape(len(points_of(self.grid)), -1)


def random_affine(generator):
    a = numpy.eye(3) + generator.uniform(-0.3, 0.3, (3, 3))
    b = generator.uniform(-2, 2, 3)
    return lambda x: x @ a.T + b


def random_rotation(generator):
    q, r = numpy.linalg.qr(generator.normal(size=(3, 3)))
    q = q * numpy.sign(numpy.diag(r))
    return q if numpy.linalg.det(q) > 0 else -q


def spacing_of(points):
    d = numpy.linalg.norm(points[:, None, :] - points[None, :, :], axis=2)
    numpy.fill_diagonal(d, numpy.inf)
    return numpy.sort(d.min(axis=1))[len(points) // 2]


def test_every_row_of_table_1_is_a_preset():
    names = [p.name for p in mgm.presets()]
    assert len(names) == len(set(names)) == 8 + 6 + 3
    for tag, (flood, filtering, motion, events) in TABLE_1.items():
        preset = next(p for p in mgm.presets() if tag in p.name)
        assert preset.classification == "%s / %s / %s / %s" % (flood, filtering, motion, "events" if events else "no events")
        assert preset.tears == events and preset.citation and preset.description
    assert sum("Fig7" in n for n in names) == 6 and sum("Fig8" in n for n in names) == 3


def test_bad_names_and_spacings_are_told():
    with pytest.raises(ValueError, match="no preset named 'SOFA'.*ACF07-SOFA"):
        mgm.apply_preset("SOFA", mgm.vtkMGMFlood())
    with pytest.raises(ValueError, match="MKN04 measures distances in particle spacings"):
        mgm.apply_preset("MKN04", mgm.vtkMGMFlood(), spacing=0.0)
    flood = mgm.vtkMGMFlood()
    flood.SetMaximumNumberOfParticles(3)
    with pytest.raises(ValueError):
        mgm.apply_preset("MKN04", flood, spacing=-1.0)
    assert flood.GetMaximumNumberOfParticles() == 3, "a refused preset changes nothing"


def test_particle_spacing_is_the_median_nearest_neighbour_distance():
    points = rng(1501).uniform(0, 5, (60, 3))
    assert mgm.particle_spacing(producer(mgm_points(points))) == pytest.approx(spacing_of(points), rel=1e-12)


def mgm_points(points):
    from mgm_testing import particle_set
    return particle_set(points)


def test_barycentric_preset_reproduces_any_affine_motion():
    generator = rng(1502)
    affine = random_affine(generator)
    scene = Scene(full_name("ACF07"), generator, affine)
    numpy.testing.assert_allclose(scene.moved_mesh(), affine(points_of(scene.grid)), atol=1e-9)


@pytest.mark.parametrize("preset", RBF)
def test_rbf_presets_reproduce_an_affine_motion(preset):
    generator = rng(1503)
    affine = random_affine(generator)
    scene = Scene(preset, generator, affine)
    numpy.testing.assert_allclose(scene.moved_mesh(), affine(points_of(scene.grid)), atol=1e-7)


@pytest.mark.parametrize("preset", RBF + [full_name("ACF07")])
@pytest.mark.parametrize("scale", [1e-12, 1e-9, 1e-6, 1e6, 1e9, 1e12])
def test_affine_presets_reproduce_an_affine_motion_at_any_scale(preset, scale):
    """The systems are solved in the particles' own units: a box of 6 x 4 x 3 times `scale`
    moves by an affine map to 1e-9 of its size."""
    generator = rng(1507)
    a = numpy.eye(3) + generator.uniform(-0.3, 0.3, (3, 3))
    b = generator.uniform(-2, 2, 3) * scale
    affine = lambda x: x @ a.T + b  # noqa: E731
    scene = Scene(preset, generator, affine, scale)
    error = numpy.abs(scene.moved_mesh() - affine(points_of(scene.grid))).max()
    print("%s at scale %g: largest error %.3g of the size" % (preset, scale, error / (7 * scale)))
    assert error <= 1e-9 * 7 * scale


@pytest.mark.parametrize("preset", ["Fig7-AtLeast10-Mean", "Fig7-AtLeast24-Mean", "MHHR07"])
def test_mean_presets_reproduce_a_translation(preset):
    generator = rng(1504)
    shift = generator.uniform(-3, 3, 3)
    scene = Scene(preset, generator, lambda x: x + shift)
    numpy.testing.assert_allclose(scene.moved_mesh(), points_of(scene.grid) + shift, atol=1e-12)


def kabsch(rest, moved):
    """The best rotation and the centroids of a rigid fit, rest -> moved (numpy's SVD)."""
    a, b = rest.mean(axis=0), moved.mean(axis=0)
    u, _, vt = numpy.linalg.svd((moved - b).T @ (rest - a))
    d = numpy.diag([1, 1, numpy.sign(numpy.linalg.det(u @ vt))])
    return u @ d @ vt, a, b


def spans_a_plane(points):
    return len(points) >= 3 and numpy.linalg.matrix_rank(points - points.mean(axis=0), tol=1e-6) >= 2


@pytest.mark.parametrize("preset", SHAPE_MATCHING)
def test_rigid_shape_matching_moves_every_cluster_rigidly(preset):
    """Whatever the particles do: each cluster moves by the best rigid fit of its particles
    (computed here by numpy's SVD), so distances within a cluster are kept."""
    generator = rng(1505)
    scene = Scene(preset, generator, lambda x: x * [1.6, 0.8, 1.2] + generator.normal(0, 0.3, x.shape))
    moved, rest = scene.moved_mesh(), points_of(scene.grid)
    clusters = point_array(scene.filter.GetOutput(), "MGM_Cluster")
    fitted = 0
    for v, row in enumerate(scene.association()):
        kept = row[row >= 0]
        if spans_a_plane(scene.rest[kept]):
            rotation, a, b = kabsch(scene.rest[kept], scene.moved[kept])
            numpy.testing.assert_allclose(moved[v], rotation @ (rest[v] - a) + b, atol=1e-9, err_msg="vertex %d" % v)
            fitted += 1
    assert fitted > 0
    for c in numpy.unique(clusters):
        members = numpy.flatnonzero(clusters == c)
        before = numpy.linalg.norm(rest[members, None] - rest[None, members], axis=2)
        after = numpy.linalg.norm(moved[members, None] - moved[None, members], axis=2)
        numpy.testing.assert_allclose(after, before, atol=1e-9, err_msg="cluster %d" % c)


@pytest.mark.parametrize("preset", SHAPE_MATCHING)
def test_rigid_particle_motion_moves_clusters_of_three_or_more_exactly(preset):
    generator = rng(1506)
    rotation, shift = random_rotation(generator), generator.uniform(-2, 2, 3)
    scene = Scene(preset, generator, lambda x: x @ rotation.T + shift)
    moved, rest = scene.moved_mesh(), points_of(scene.grid)
    ids = scene.association()
    exact = [v for v, row in enumerate(ids) if spans_a_plane(scene.rest[row[row >= 0]])]
    assert len(exact) > 0
    numpy.testing.assert_allclose(moved[exact], rest[exact] @ rotation.T + shift, atol=1e-9)


def test_direct_mapping_moves_each_vertex_with_its_nearest_particle():
    generator = rng(1507)
    scene = Scene(full_name("MHHR07"), generator, lambda x: x + generator.normal(0, 0.4, x.shape))
    rest = points_of(scene.grid)
    nearest = numpy.argmin(numpy.linalg.norm(rest[:, None] - scene.rest[None], axis=2), axis=1)
    numpy.testing.assert_allclose(scene.moved_mesh() - rest, (scene.moved - scene.rest)[nearest], atol=1e-12)


@pytest.mark.parametrize("tag", sorted(RADIUS))
def test_distance_based_presets_keep_no_particle_beyond_their_radius(tag):
    generator = rng(1508)
    scene = Scene(full_name(tag), generator, lambda x: x)
    radius = RADIUS[tag] * spacing_of(scene.rest)
    rest = points_of(scene.grid)
    distances = numpy.linalg.norm(rest[:, None] - scene.rest[None], axis=2)
    for v, row in enumerate(scene.association()):
        kept = row[row >= 0]
        if distances[v].min() <= radius:
            assert numpy.all(distances[v, kept] <= radius * (1 + 1e-12)), "vertex %d" % v
        else:  # no particle within the radius: the nearest one (Unreached = nearest particle)
            assert list(kept) == [numpy.argmin(distances[v])]


@pytest.mark.parametrize("preset", [p.name for p in mgm.presets()])
def test_presets_with_events_tear_and_the_others_never(preset):
    generator = rng(1509)
    scene = Scene(preset, generator, lambda x: x * [2.5, 1, 1])
    assert scene.tear.UpdateTimeStep(1.0)
    events = scene.tear.GetOutput().GetFieldData().GetArray("MGM_TearEvents")
    count = events.GetNumberOfTuples() if events else 0
    tears = next(p.tears for p in mgm.presets() if p.name == preset)
    assert (count > 0) == tears, "%s: %d events" % (preset, count)


@pytest.mark.parametrize("preset", [p.name for p in mgm.presets()])
def test_every_vertex_keeps_a_particle(preset):
    scene = Scene(preset, rng(1510), lambda x: x)
    assert numpy.all((scene.association() >= 0).any(axis=1))
