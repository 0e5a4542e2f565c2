# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkMGMMotionMap's methods through `import mgm`: exact on the motions they can carry,
the weighted-mean formula in numpy, kernels as objects, singular sets reported."""
import numpy
import pytest
from mgm_testing import Chain, Errors, inside_beam, particle_reader, point_array, points_of, rng, write_motion_csv
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

import mgm


def rotation(g):
    q = g.normal(size=4)
    w, x, y, z = q / numpy.linalg.norm(q)
    return numpy.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def chain_for(beam, tmp_path, frames, method, count=6, k=8, mode="Count", **settings):
    csv = write_motion_csv(tmp_path / "motion.csv", range(len(frames)), range(len(frames[0])), frames)
    chain = Chain(beam, particle_reader(csv), k=k, count=count, method=method)
    if mode == "NonPlanar":
        chain.filter.SetModeToNonPlanar()
    for name, value in settings.items():
        getattr(chain.motion, "Set" + name)(value)
    return chain


@pytest.mark.parametrize("method,settings", [
    ("Barycentric", {}), ("RBF", {}), ("RBF", {"Kernel": mgm.vtkMGMThinPlateSplineKernel()}),
    ("ShapeMatching", {"ShapeMatchingMode": 0}), ("ShapeMatching", {"ShapeMatchingMode": 1}),
    ("ShapeMatching", {"ShapeMatchingMode": 2})])
def test_rigid_motion_moves_the_beam_rigidly(beam, tmp_path, method, settings):
    g = rng(4301)
    rest = inside_beam(g, 40)
    r, t = rotation(g), numpy.array([0.5, -1.0, 2.0])
    chain = chain_for(beam, tmp_path, [rest, rest @ r.T + t], method, count=10, k=10,
                      mode="NonPlanar" if method == "Barycentric" else "Count", **settings)
    expected = points_of(beam.GetOutput()) @ r.T + t
    numpy.testing.assert_allclose(points_of(chain.at(1)), expected, rtol=0, atol=1e-9)


@pytest.mark.parametrize("method", ["Barycentric", "RBF"])
def test_affine_motion_is_reproduced(beam, tmp_path, method):
    g = rng(4302)
    rest = inside_beam(g, 30)
    a = numpy.eye(3) + g.uniform(-0.3, 0.3, size=(3, 3))
    t = g.uniform(-1, 1, size=3)
    chain = chain_for(beam, tmp_path, [rest, rest @ a.T + t], method, count=8, k=8,
                      mode="NonPlanar" if method == "Barycentric" else "Count")
    numpy.testing.assert_allclose(points_of(chain.at(1)), points_of(beam.GetOutput()) @ a.T + t, atol=1e-9)


def test_weighted_mean_is_eq_4_and_5(beam, tmp_path):
    g = rng(4303)
    rest = inside_beam(g, 15)
    moved = rest + g.normal(scale=0.3, size=rest.shape)
    kernel = mgm.vtkMGMInverseMultiquadricKernel()
    kernel.SetShapeParameter(0.7)
    chain = chain_for(beam, tmp_path, [rest, moved], "WeightedMean", count=5, k=5, Kernel=kernel)
    out = chain.at(1)
    nodes = points_of(beam.GetOutput())
    ids = point_array(out, "MGM_ParticleIds")
    phi = 1.0 / numpy.sqrt(1.0 + (0.7 * numpy.linalg.norm(rest[ids] - nodes[:, None], axis=2)) ** 2)
    lam = phi / phi.sum(axis=1, keepdims=True)  # eq. 5
    expected = nodes + numpy.einsum("nk,nkc->nc", lam, (moved - rest)[ids])  # eq. 4
    numpy.testing.assert_allclose(points_of(out), expected, atol=1e-13)
    assert kernel.Evaluate(2.0) == pytest.approx(1.0 / numpy.sqrt(1.0 + 1.96))
    # the kernel is an object: changing it re-maps
    kernel.SetShapeParameter(3.0)
    assert not numpy.allclose(points_of(chain.at(1)), expected)


def test_rbf_interpolates_the_particles(beam, tmp_path):
    """A vertex at a particle's rest position moves with that particle."""
    g = rng(4304)
    nodes = points_of(beam.GetOutput())
    rest = nodes[g.choice(len(nodes), size=12, replace=False)]
    moved = rest + g.normal(scale=0.4, size=rest.shape)
    chain = chain_for(beam, tmp_path, [rest, moved], "RBF", count=4, k=4)
    out = points_of(chain.at(1))
    for p, q in zip(rest, moved):
        vertex = numpy.argmin(numpy.linalg.norm(nodes - p, axis=1))
        numpy.testing.assert_allclose(out[vertex], q, atol=1e-9)


def test_increasing_kernel_for_the_weighted_mean_is_refused(beam, tmp_path):
    g = rng(4305)
    rest = inside_beam(g, 6)
    chain = chain_for(beam, tmp_path, [rest, rest + 1], "WeightedMean", count=3, k=3,
                      Kernel=mgm.vtkMGMMultiquadricKernel())
    errors = Errors(chain.motion)
    chain.motion.UpdateTimeStep(1)
    assert "increases with distance" in errors.text(), errors.text()


def test_coplanar_particles_are_reported_with_the_fallback(beam, tmp_path):
    g = rng(4306)
    flat = numpy.column_stack([g.uniform(0, 10, 12), g.uniform(-1, 1, 12), numpy.zeros(12)])
    chain = chain_for(beam, tmp_path, [flat, flat + [0.2, 0.1, 0.0]], "Barycentric", count=4, k=4)
    warnings = []

    @calldata_type(VTK_STRING)
    def on_warning(_o, _e, message):
        warnings.append(message)

    chain.motion.AddObserver("WarningEvent", on_warning)
    out = chain.at(1)
    # expected from the setting: said once as information, counted, no warning
    assert not warnings, warnings
    assert chain.motion.GetNumberOfFallbacks() > 0 and "coplanar" in chain.motion.GetFallbackReason()
    # the fallback (the mean) still carries the translation exactly
    numpy.testing.assert_allclose(points_of(out), points_of(beam.GetOutput()) + [0.2, 0.1, 0.0], atol=1e-12)


def test_the_rest_shape_mapping_is_kept_while_time_moves(beam, tmp_path):
    g = rng(4307)
    rest = inside_beam(g, 20)
    frames = [rest] + [rest + g.normal(scale=0.2, size=rest.shape) for _ in range(4)]
    chain = chain_for(beam, tmp_path, frames, "RBF", count=6, k=6)
    first = [points_of(chain.at(t)).copy() for t in range(5)]
    again = [points_of(chain.at(t)).copy() for t in (4, 2, 0, 3, 1)]
    for t, p in zip((4, 2, 0, 3, 1), again):
        numpy.testing.assert_array_equal(p, first[t])


def affine_frames(g, rest, count):
    frames = [rest]
    for _ in range(count - 1):
        a = numpy.eye(3) + g.uniform(-0.2, 0.2, size=(3, 3))
        frames.append(rest @ a.T + g.uniform(-0.5, 0.5, size=3))
    return frames


def rigid_frames(g, rest, count):
    return [rest] + [rest @ rotation(g).T + g.uniform(-1, 1, size=3) for _ in range(count - 1)]


@pytest.mark.parametrize("method,frames_of,tolerance", [
    ("Mean", None, 1e-12), ("Translation", None, 1e-12), ("Barycentric", affine_frames, 1e-9),
    ("RBF", affine_frames, 1e-9), ("ShapeMatching", rigid_frames, 1e-9)])
def test_previous_and_initial_references_agree_where_they_must(beam, tmp_path, method, frames_of, tolerance):
    g = rng(4401)
    rest = inside_beam(g, 30)
    frames = frames_of(g, rest, 5) if frames_of else [rest] + [rest + g.normal(scale=0.3, size=rest.shape)
                                                                for _ in range(4)]
    mode = "NonPlanar" if method == "Barycentric" else "Count"
    initial = chain_for(beam, tmp_path, frames, method, count=8, k=8, mode=mode)
    previous = chain_for(beam, tmp_path, frames, method, count=8, k=8, mode=mode)
    previous.motion.SetReferenceToPrevious()
    for t in range(5):
        numpy.testing.assert_allclose(points_of(previous.at(t)), points_of(initial.at(t)), atol=tolerance,
                                      err_msg="%s at %d" % (method, t))


def test_previous_reference_is_eq_2_step_by_step(beam, tmp_path):
    """Weighted mean on the previous frame, against the same steps done in numpy."""
    g = rng(4402)
    rest = inside_beam(g, 12)
    frames = [rest]
    for _ in range(4):
        frames.append(frames[-1] + g.normal(scale=0.25, size=rest.shape))
    chain = chain_for(beam, tmp_path, frames, "WeightedMean", count=4, k=4)
    chain.motion.SetReferenceToPrevious()
    ids = point_array(chain.at(0), "MGM_ParticleIds")
    x = points_of(beam.GetOutput())
    for t in range(1, 5):
        phi = numpy.exp(-numpy.linalg.norm(frames[t - 1][ids] - x[:, None], axis=2) ** 2)  # gaussian, e = 1
        x = x + numpy.einsum("nk,nkc->nc", phi / phi.sum(axis=1, keepdims=True), (frames[t] - frames[t - 1])[ids])
        numpy.testing.assert_allclose(points_of(chain.at(t)), x, atol=1e-12, err_msg="frame %d" % t)
    initial = chain_for(beam, tmp_path, frames, "WeightedMean", count=4, k=4)
    assert not numpy.allclose(points_of(initial.at(4)), x, atol=1e-6), "the references should differ here"


def test_previous_reference_scrubs_to_the_same_frames(beam, tmp_path):
    g = rng(4403)
    rest = inside_beam(g, 20)
    frames = [rest] + [rest + g.normal(scale=0.3, size=rest.shape) for _ in range(5)]
    chain = chain_for(beam, tmp_path, frames, "RBF", count=6, k=6)
    chain.motion.SetReferenceToPrevious()
    forward = [points_of(chain.at(t)).copy() for t in range(6)]
    for t in (3, 5, 1, 4, 0, 5, 2):
        numpy.testing.assert_array_equal(points_of(chain.at(t)), forward[t], err_msg="frame %d" % t)
    # a change upstream starts again from the first frame, and the shared source still works
    chain.flood.SetMaximumNumberOfParticles(7)
    numpy.testing.assert_allclose(points_of(chain.at(4)), forward[4], atol=1e-12)
    chain.motion.SetReferenceToInitial()
    assert not numpy.array_equal(points_of(chain.at(4)), forward[4])


def test_shape_matching_weights_omega(beam):
    """Eq. 1's omega: a heavy particle pulls the fit to itself; the translation stays exact."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    g = rng(4404)
    rest = inside_beam(g, 10)
    moved = rest + g.normal(scale=0.3, size=rest.shape)
    omega = numpy.ones(10)
    omega[3] = 1000.0

    def particles(positions, weights):
        poly, pts, w = vtkPolyData(), vtkPoints(), vtkDoubleArray()
        pts.SetDataTypeToDouble()
        w.SetName("Omega")
        for p, c in zip(positions, weights):
            pts.InsertNextPoint(*p)
            w.InsertNextValue(c)
        poly.SetPoints(pts)
        poly.GetPointData().AddArray(w)
        return poly

    def run(weights, name):
        flood = mgm.vtkMGMFlood()
        flood.SetInputConnection(beam.GetOutputPort())
        flood.SetInputData(1, particles(rest, weights))
        flood.SetMaximumNumberOfParticles(10)
        select = mgm.vtkMGMFilter()
        select.SetInputConnection(flood.GetOutputPort())
        select.SetModeToCount()
        select.SetCount(10)
        motion = mgm.vtkMGMMotionMap()
        motion.SetInputConnection(select.GetOutputPort())
        motion.SetInputData(1, particles(moved, weights))
        motion.SetMethodToShapeMatching()
        motion.SetShapeMatchingWeightArrayName(name)
        motion.Update()
        return points_of(motion.GetOutput())

    plain, weighted = run(numpy.ones(10), "Omega"), run(omega, "Omega")
    numpy.testing.assert_array_equal(run(omega, None), plain)  # no array named: omega = 1
    nodes = points_of(beam.GetOutput())
    # the weighted centroid follows particle 3: the vertex nearest to it moves almost with it
    v = numpy.argmin(numpy.linalg.norm(nodes - rest[3], axis=1))
    assert numpy.linalg.norm((weighted[v] - nodes[v]) - (moved[3] - rest[3])) < \
        numpy.linalg.norm((plain[v] - nodes[v]) - (moved[3] - rest[3]))


def test_global_thin_plate_rbf_is_scipys_interpolant(beam, tmp_path):
    """Every vertex driven by all 30 particles (one cluster): the thin-plate RBF with its
    affine term is scipy's RBFInterpolator(kernel="thin_plate_spline", degree=1) of the
    particles' displacements, within 1e-9 relative."""
    from scipy.interpolate import RBFInterpolator
    g = rng(4305)
    rest = inside_beam(g, 30)
    moved = rest + g.normal(scale=0.3, size=rest.shape)
    chain = chain_for(beam, tmp_path, [rest, moved], "RBF", count=30, k=30,
                      Kernel=mgm.vtkMGMThinPlateSplineKernel())
    out = chain.at(1)
    nodes = points_of(beam.GetOutput())
    assert len(numpy.unique(point_array(out, "MGM_Cluster"))) == 1, "one cluster of all the particles"
    expected = RBFInterpolator(rest, moved - rest, kernel="thin_plate_spline", degree=1)(nodes)
    got = point_array(out, "MGM_Displacement")
    scale = numpy.abs(expected).max()
    assert numpy.abs(got - expected).max() <= 1e-9 * scale, numpy.abs(got - expected).max() / scale


def test_a_frame_kept_by_the_user_is_not_overwritten(beam, tmp_path):
    """The motion map writes the next frame into the last one's arrays only when nothing
    but its output holds them: points and displacements kept from frame 1 stay frame 1."""
    g = rng(4306)
    rest = inside_beam(g, 10)
    frames = [rest + 0.2 * t * g.normal(size=rest.shape) for t in range(4)]
    chain = chain_for(beam, tmp_path, frames, "Mean", count=2, k=2)
    first = chain.at(1)
    kept_points, kept_displacement = first.GetPoints(), first.GetPointData().GetArray("MGM_Displacement")
    values = points_of(first).copy(), numpy_support.vtk_to_numpy(kept_displacement).copy()
    for t in (2, 3):
        out = chain.at(t)
        assert not numpy.allclose(points_of(out), values[0]), "frame %d did not move" % t
        numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(kept_points.GetData()), values[0])
        numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(kept_displacement), values[1])
    # and frames nobody keeps are the frames of a fresh chain
    (tmp_path / "fresh").mkdir()
    fresh = chain_for(beam, tmp_path / "fresh", frames, "Mean", count=2, k=2)
    numpy.testing.assert_array_equal(points_of(chain.at(2)), points_of(fresh.at(2)))
