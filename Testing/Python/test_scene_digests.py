# SPDX-License-Identifier: GPL-3.0-or-later
"""Outputs of seeded scenes, every stage and mode, recorded as digests: a change of the
code's structure must leave every bit of them as it was.

Each scene builds a small seeded mesh and motion, runs the chain with one setting, and
hashes (SHA-256) the outputs: point coordinates, every point, cell and field array, cell
connectivity, offsets and types. `scene_digests.json` holds the recorded digests; a
failure names the scene and the arrays that changed. After a deliberate change of
behaviour, record again and say why in the commit:
    MGM_RECORD_DIGESTS=1 ctest --test-dir build -R python.test_scene_digests
"""
import hashlib
import json
import os
import sys

import numpy
import pytest
from mgm_testing import Errors, Motion, particle_reader, write_motion_csv
from meshes import mesh_of
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, VTK_TETRA, VTK_WEDGE
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer

import mgm

DIGESTS = os.path.join(os.path.dirname(__file__), "scene_digests.json")
SEED = 20261215
TIMES = (0.0, 1.0, 2.0)
THREADS = 0  # every stage's NumberOfThreads (0: the default)


def _array_bytes(array):
    values = numpy_support.vtk_to_numpy(array)
    return str(values.dtype).encode() + str(values.shape).encode() + numpy.ascontiguousarray(values).tobytes()


def digests_of(label, dataset):
    """{label/part: sha256 prefix} of one output data set."""
    parts = {}

    def add(name, payload):
        parts[label + "/" + name] = hashlib.sha256(payload).hexdigest()[:20]

    if dataset.GetPoints() is not None:
        add("points", _array_bytes(dataset.GetPoints().GetData()))
    for kind, data in (("point", dataset.GetPointData()), ("cell", dataset.GetCellData()),
                       ("field", dataset.GetFieldData())):
        for i in range(data.GetNumberOfArrays()):
            array = data.GetAbstractArray(i)
            if array is not None and hasattr(array, "GetNumberOfComponents") and data.GetArray(i) is not None:
                add(kind + ":" + array.GetName(), _array_bytes(array))
    if hasattr(dataset, "GetCells") and dataset.GetCells() is not None and dataset.IsA("vtkUnstructuredGrid"):
        cells = dataset.GetCells()
        add("connectivity", _array_bytes(cells.GetConnectivityArray()))
        add("offsets", _array_bytes(cells.GetOffsetsArray()))
        add("types", _array_bytes(dataset.GetCellTypesArray()))
        if dataset.GetFaces() is not None:
            add("faces", _array_bytes(dataset.GetFaces()))
    if dataset.IsA("vtkPolyData"):
        for name in ("Polys", "Lines", "Verts"):
            cells = getattr(dataset, "Get" + name)()
            if cells.GetNumberOfCells():
                add(name.lower(), _array_bytes(cells.GetConnectivityArray()) + _array_bytes(cells.GetOffsetsArray()))
    return parts


class Scene:
    """A seeded box mesh of one cell type and a seeded particle motion over TIMES: a
    stretch along x with a bend, growing in time (pairs elongate past 1.5 at the end)."""

    def __init__(self, cell_type=VTK_TETRA, n=(5, 3, 2), particles=14, seed=SEED, stretch_rate=0.45):
        generator = numpy.random.default_rng(seed)
        self.grid = mesh_of(cell_type, n)
        bounds = numpy.array(self.grid.GetBounds()).reshape(3, 2)
        rest = generator.uniform(bounds[:, 0] + 0.1, bounds[:, 1] - 0.1, size=(particles, 3))
        centre = bounds.mean(axis=1)
        frames = []
        for t in TIMES:
            p = rest - centre
            stretch = 1.0 + stretch_rate * t
            bend = 0.08 * t * p[:, 0] ** 2
            moved = numpy.column_stack([p[:, 0] * stretch, p[:, 1] + bend, p[:, 2] + 0.05 * t * p[:, 1]])
            frames.append(moved + centre + generator.normal(0.0, 0.01 * t, size=moved.shape))
        self.positions = frames
        self.ids = numpy.arange(particles) * 3 + 5  # ids that are not indices
        self.producer = vtkTrivialProducer()
        self.producer.SetOutput(self.grid)
        self.motion = Motion(TIMES, frames, ids=self.ids)
        self.stages = []

    def flood(self, **settings):
        return self._stage(mgm.vtkMGMFlood(), self.producer, settings)

    def filter(self, upstream, **settings):
        return self._stage(mgm.vtkMGMFilter(), upstream, settings)

    def motion_map(self, upstream, **settings):
        return self._stage(mgm.vtkMGMMotionMap(), upstream, settings)

    def tear(self, upstream, **settings):
        return self._stage(mgm.vtkMGMTear(), upstream, settings)

    def _stage(self, algorithm, upstream, settings):
        algorithm.SetNumberOfThreads(THREADS)
        algorithm.SetInputConnection(upstream.GetOutputPort())
        algorithm.SetSourceConnection(self.motion.GetOutputPort())
        for name, value in settings.items():
            if name.startswith("To"):  # SetModeToCount() and the like: ToX=("Mode", ...)
                getattr(algorithm, "Set" + value + name)()
            elif isinstance(value, tuple):
                getattr(algorithm, "Set" + name)(*value)
            else:
                getattr(algorithm, "Set" + name)(value)
        self.stages.append(algorithm)
        return algorithm


def _set(algorithm, **settings):
    for name, value in settings.items():
        if isinstance(value, tuple):
            getattr(algorithm, "Set" + name)(*value)
        else:
            getattr(algorithm, "Set" + name)(value)
    return algorithm


def _enum(algorithm, *choices):
    """_enum(flood, "MetricToTopological", "RootModeToNearestVertices")"""
    for choice in choices:
        getattr(algorithm, "Set" + choice)()
    return algorithm


def _outputs(*pairs):
    digests = {}
    for label, algorithm, time in pairs:
        errors = Errors(algorithm)
        if time is None:
            algorithm.Update()
        else:
            algorithm.UpdateTimeStep(time)
        assert not errors.messages, "%s at %s: %s" % (label, time, errors.text())
        for port in range(algorithm.GetNumberOfOutputPorts()):
            data = algorithm.GetOutputDataObject(port)
            digests.update(digests_of("%s[%d]" % (label, port), data))
    return digests


def flood_scene(*choices, cell_type=VTK_TETRA, **settings):
    def run():
        s = Scene(cell_type)
        flood = _set(_enum(s.flood(), *choices), **settings)
        return _outputs(("flood", flood, None))
    return run


def _node_arrays(grid):
    generator = numpy.random.default_rng(SEED + 1)
    for data, count in ((grid.GetPointData(), grid.GetNumberOfPoints()), (grid.GetCellData(), grid.GetNumberOfCells())):
        for name in ("ArcCost", "NodeCost"):
            array = numpy_support.numpy_to_vtk(generator.uniform(0.5, 2.0, count), deep=1)
            array.SetName(name)
            data.AddArray(array)


def hybrid_scene(node_dimension):
    def run():
        s = Scene()
        _node_arrays(s.grid)
        flood = _enum(s.flood(), "MetricToHybrid")
        _set(flood, NodeDimension=node_dimension, ArcDimension=1 if node_dimension == 0 else 2,
             ArcWeightArrayName="ArcCost", NodeWeightArrayName="NodeCost")
        return _outputs(("flood", flood, None))
    return run


def filter_scene(*choices, metric="MetricToGeometric", **settings):
    def run():
        s = Scene()
        flood = _enum(s.flood(), metric)
        flood.SetMaximumNumberOfParticles(6)
        filt = _set(_enum(s.filter(flood), *choices), **settings)
        return _outputs(("filter", filt, None))
    return run


def motion_scene(*choices, kernel=None, shape=None, filter_choices=("ModeToCount",), count=4, topological=False,
                 cell_type=VTK_TETRA, **settings):
    def run():
        s = Scene(cell_type)
        flood = s.flood()
        flood.SetMaximumNumberOfParticles(8)
        if topological:
            _enum(flood, "MetricToTopological")
        filt = _enum(s.filter(flood), *filter_choices)
        filt.SetCount(count)
        motion = _set(_enum(s.motion_map(filt), *choices), **settings)
        if kernel:
            k = getattr(mgm, "vtkMGM" + kernel + "Kernel")()
            if shape is not None:
                k.SetShapeParameter(shape)
            motion.SetKernel(k)
        return _outputs(("motion@1", motion, 1.0), ("motion@2", motion, 2.0))
    return run


def tear_scene(cell_type=VTK_TETRA, method="MethodToMean", stretch_rate=0.45, **settings):
    def run():
        s = Scene(cell_type, stretch_rate=stretch_rate)
        flood = _enum(s.flood(), "MetricToTopological")
        flood.SetMaximumNumberOfParticles(6)
        filt = _enum(s.filter(flood), "ModeToCount")
        filt.SetCount(3)
        motion = _enum(s.motion_map(filt), method)
        tear = _set(s.tear(motion), **settings)
        return _outputs(("tear@1", tear, 1.0), ("tear@2", tear, 2.0))
    return run


def mass_scene(scenario, **settings):
    def run():
        source = mgm.vtkMGMMassInteractionSource()
        source.SetNumberOfThreads(THREADS)
        getattr(source, "SetScenarioTo" + scenario)()
        _set(source, **settings)
        times = mgm.time_steps(source)
        return _outputs(("mass@first", source, times[0]), ("mass@last", source, times[-1]))
    return run


def csv_scene(tmp_dir):
    s = Scene()
    path = write_motion_csv(os.path.join(tmp_dir, "scene.csv"), TIMES, s.ids, s.positions)
    reader = particle_reader(path)
    return _outputs(("reader@0", reader, 0.0), ("reader@2", reader, 2.0))


SCENES = {
    # vtkMGMFlood (4.1.1)
    "flood-geometric": flood_scene("MetricToGeometric", MaximumNumberOfParticles=5),
    "flood-topological-nearest-vertex": flood_scene("MetricToTopological", MaximumNumberOfParticles=5),
    "flood-topological-nearest-vertices": flood_scene("MetricToTopological", "RootModeToNearestVertices",
                                                      NumberOfRoots=3),
    "flood-topological-enclosing-cell": flood_scene("MetricToTopological", "RootModeToEnclosingCell"),
    "flood-topological-faces": flood_scene("MetricToTopological", ArcDimension=2),
    "flood-topological-volumes": flood_scene("MetricToTopological", ArcDimension=3),
    "flood-topological-cell-nodes": flood_scene("MetricToTopological", NodeDimension=3, ArcDimension=2),
    "flood-topological-cell-nodes-vertex-arcs": flood_scene("MetricToTopological", NodeDimension=3, ArcDimension=0),
    "flood-topological-cutoff": flood_scene("MetricToTopological", Cutoff=1.5, WeightParticleId=8),
    "flood-topological-hexahedra": flood_scene("MetricToTopological", cell_type=VTK_HEXAHEDRON),
    "flood-geometric-wedges": flood_scene("MetricToGeometric", cell_type=VTK_WEDGE, MaximumNumberOfParticles=3),
    "flood-hybrid-vertex-nodes": hybrid_scene(0),
    "flood-hybrid-cell-nodes": hybrid_scene(3),
    # vtkMGMFilter (4.1.2)
    "filter-nearest": filter_scene("ModeToNearest"),
    "filter-count": filter_scene("ModeToCount", Count=3),
    "filter-interval": filter_scene("ModeToInterval", Interval=(0.0, 1.2)),
    "filter-relative-interval": filter_scene("ModeToInterval", Interval=(1.0, 1.6), RelativeInterval=True),
    "filter-at-least": filter_scene("ModeToAtLeast", Count=2, Interval=(0.0, 0.8)),
    "filter-non-planar": filter_scene("ModeToNonPlanar"),
    "filter-inside-volume": filter_scene("ModeToInsideVolume", "UnreachedToNearestParticle",
                                         metric="MetricToTopological"),
    "filter-cutoff-unreached-static": filter_scene("ModeToInterval", "UnreachedToStatic", Interval=(0.0, 0.5)),
    # vtkMGMMotionMap (4.2)
    "motion-translation": motion_scene("MethodToTranslation", filter_choices=("ModeToNearest",)),
    "motion-mean": motion_scene("MethodToMean"),
    "motion-weighted-mean-gaussian": motion_scene("MethodToWeightedMean", kernel="Gaussian", shape=0.8),
    "motion-rbf-shifted-log": motion_scene("MethodToRBF", kernel="ShiftedLog", shape=0.5, count=6),
    "motion-weighted-mean-inverse-quadratic": motion_scene("MethodToWeightedMean", kernel="InverseQuadratic",
                                                           shape=1.2),
    "motion-weighted-mean-inverse-multiquadric": motion_scene("MethodToWeightedMean", kernel="InverseMultiquadric",
                                                              shape=1.0),
    "motion-barycentric": motion_scene("MethodToBarycentric", filter_choices=("ModeToNonPlanar",)),
    "motion-rbf-thin-plate": motion_scene("MethodToRBF", kernel="ThinPlateSpline", count=8),
    "motion-rbf-multiquadric-no-polynomial": motion_scene("MethodToRBF", kernel="Multiquadric", shape=0.7, count=8,
                                                          PolynomialTerm=False),
    "motion-rbf-gaussian": motion_scene("MethodToRBF", kernel="Gaussian", shape=0.6, count=6),
    "motion-shape-matching-rigid": motion_scene("MethodToShapeMatching", "ShapeMatchingModeToRigid"),
    "motion-shape-matching-linear": motion_scene("MethodToShapeMatching", "ShapeMatchingModeToLinear", count=5,
                                                 Beta=0.5),
    "motion-shape-matching-quadratic": motion_scene("MethodToShapeMatching", "ShapeMatchingModeToQuadratic", count=8,
                                                    Beta=0.3),
    "motion-reference-previous": motion_scene("MethodToWeightedMean", "ReferenceToPrevious", kernel="Gaussian",
                                              shape=0.8),
    "motion-topological-mean": motion_scene("MethodToMean", topological=True),
    "motion-hexahedra-shape-matching": motion_scene("MethodToShapeMatching", cell_type=VTK_HEXAHEDRON),
    # vtkMGMTear (4.3)
    "tear-elongation": tear_scene(ElongationThreshold=1.5),
    "tear-elongation-one-per-step": tear_scene(ElongationThreshold=1.4, MaximumTearsPerStep=1),
    "tear-compression": tear_scene(stretch_rate=-0.25, ElongationThreshold=0.0, CompressionThreshold=0.8),
    "tear-edge-events": tear_scene(ParticleEvents=False, EdgeEvents=True, ElongationThreshold=1.6),
    "tear-hexahedra-unsew": tear_scene(VTK_HEXAHEDRON, ElongationThreshold=1.5),
    "tear-wedges-shape-matching": tear_scene(VTK_WEDGE, method="MethodToShapeMatching", ElongationThreshold=1.5),
    # vtkMGMMassInteractionSource
    "mass-pull-apart": mass_scene("PullApart", LatticeSpacing=0.5, NumberOfOutputs=6),
    "mass-drop": mass_scene("Drop", LatticeSpacing=0.5, NumberOfOutputs=6),
    "mass-twist": mass_scene("Twist", LatticeSpacing=0.5, NumberOfOutputs=6),
    "mass-plastic-bend": mass_scene("PlasticBend", LatticeSpacing=0.5, NumberOfOutputs=6),
    "mass-sampled": mass_scene("PullApart", NumberOfSamples=60, NumberOfNeighbors=5, NumberOfOutputs=4,
                               Network=1),
}


def _recorded():
    if not os.path.exists(DIGESTS):
        return {}
    with open(DIGESTS) as f:
        return json.load(f)


@pytest.fixture(scope="module")
def recorded():
    digests = _recorded()
    yield digests
    if os.environ.get("MGM_RECORD_DIGESTS"):
        with open(DIGESTS, "w") as f:
            json.dump(digests, f, indent=1, sort_keys=True)
            f.write("\n")


def _check(recorded, name, digests):
    print("seed", SEED, "scene", name)
    if os.environ.get("MGM_RECORD_DIGESTS"):
        recorded[name] = digests
        return
    assert name in recorded, name + " has no recorded digests: record them (see the module's docstring)"
    expected = recorded[name]
    changed = sorted(k for k in set(expected) | set(digests) if expected.get(k) != digests.get(k))
    assert not changed, "%s: these outputs changed: %s" % (name, ", ".join(changed))


def test_there_are_enough_scenes():
    assert len(SCENES) + 1 >= 30


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene(recorded, name):
    _check(recorded, name, SCENES[name]())


def test_particle_reader_scene(recorded, tmp_path):
    _check(recorded, "reader-csv", csv_scene(str(tmp_path)))


@pytest.mark.parametrize("threads", [1, 2, 4])
def test_every_scene_is_the_same_with_1_2_and_4_threads(recorded, monkeypatch, threads):
    """SetNumberOfThreads on every stage and the source: the recorded outputs, bit for bit."""
    if os.environ.get("MGM_RECORD_DIGESTS"):
        pytest.skip("recording")
    monkeypatch.setattr(sys.modules[__name__], "THREADS", threads)
    for name in sorted(SCENES):
        _check(recorded, name, SCENES[name]())


def test_outputs_do_not_depend_on_the_thread_count():
    """The digests of a few scenes with one thread equal those with all threads."""
    import subprocess
    import sys
    names = ["flood-topological-nearest-vertex", "motion-rbf-thin-plate", "motion-shape-matching-linear",
             "tear-elongation", "mass-pull-apart"]
    script = ("import json, sys; sys.path.insert(0, %r); import test_scene_digests as t; "
              "print(json.dumps({n: t.SCENES[n]() for n in %r}))" % (os.path.dirname(__file__), names))
    runs = []
    for threads in ("1", "2"):
        env = dict(os.environ, OMP_NUM_THREADS=threads)
        done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, check=True)
        runs.append(json.loads(done.stdout.strip().splitlines()[-1]))
    assert runs[0] == runs[1]
