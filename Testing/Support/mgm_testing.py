# SPDX-License-Identifier: GPL-3.0-or-later
"""What the Python tests share: data paths, seeded motions and particle sets, the MGM
chain, error collection (the box meshes of every cell type are in meshes.py).

CTest sets PYTHONPATH (the build's `mgm` package, Testing/Python, Testing/Support, Data)
and MGM_SOURCE_DIR / MGM_BUILD_DIR / MGM_RENDER_PYTHON; run one file by hand with the same
environment, e.g.
    ctest --test-dir build -R python.test_pipeline -V
"""
import os

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline, vtkTrivialProducer
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

import mgm

SOURCE_DIR = os.environ.get("MGM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD_DIR = os.environ.get("MGM_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))


def data_file(name):
    """A committed file of Data/, or a mesh the build made in <build>/Data."""
    for directory in (os.path.join(SOURCE_DIR, "Data"), os.path.join(BUILD_DIR, "Data")):
        path = os.path.join(directory, name)
        if os.path.exists(path):
            return path
    raise FileNotFoundError(name + " is neither in Data/ nor in the build's Data/")


def read_mesh(name):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(data_file(name))
    reader.Update()
    return reader


def points_of(dataset):
    return numpy_support.vtk_to_numpy(dataset.GetPoints().GetData()).astype(float)


def point_array(dataset, name):
    array = dataset.GetPointData().GetArray(name)
    assert array is not None, "no point array " + name
    return numpy_support.vtk_to_numpy(array)


def rng(seed):
    """A seeded generator; the seed is printed so a failure can be replayed."""
    print("seed", seed)
    return numpy.random.default_rng(seed)


def write_motion_csv(path, times, ids, positions):
    """positions[f][i] is particle ids[i] at times[f]."""
    with open(path, "w") as out:
        out.write("time,id,x,y,z\n")
        for time, frame in zip(times, positions):
            for pid, p in zip(ids, frame):
                out.write("%r,%d,%r,%r,%r\n" % (float(time), pid, float(p[0]), float(p[1]), float(p[2])))
    return str(path)


def particle_set(positions, influence=None):
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for p in positions:
        points.InsertNextPoint(*p)
    poly = vtkPolyData()
    poly.SetPoints(points)
    if influence is not None:
        array = vtkDoubleArray()
        array.SetName("Influence")
        for c in influence:
            array.InsertNextValue(c)
        poly.GetPointData().AddArray(array)
    return poly


def producer(data):
    p = vtkTrivialProducer()
    p.SetOutput(data)
    return p


def particle_reader(path):
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(str(path))
    return reader


class Chain:
    """mesh -> Flood -> Filter -> MotionMap, all fed by one particle source."""

    def __init__(self, mesh, particles, k=4, count=None, method="Mean"):
        self.mesh, self.particles = mesh, particles  # the ports do not keep their algorithms alive
        mesh_port, particles_port = mesh.GetOutputPort(), particles.GetOutputPort()
        self.flood = mgm.vtkMGMFlood()
        self.flood.SetInputConnection(mesh_port)
        self.flood.SetSourceConnection(particles_port)
        self.flood.SetMaximumNumberOfParticles(k)
        self.filter = mgm.vtkMGMFilter()
        self.filter.SetInputConnection(self.flood.GetOutputPort())
        self.filter.SetSourceConnection(particles_port)
        if count is None:
            self.filter.SetModeToNearest()
        else:
            self.filter.SetModeToCount()
            self.filter.SetCount(count)
        self.motion = mgm.vtkMGMMotionMap()
        self.motion.SetInputConnection(self.filter.GetOutputPort())
        self.motion.SetSourceConnection(particles_port)
        getattr(self.motion, "SetMethodTo" + method)()

    def at(self, time):
        assert self.motion.UpdateTimeStep(time), "update at %g failed" % time
        return self.motion.GetOutput()


def tear_of(chain, particles, **settings):
    """vtkMGMTear after the chain's motion map, with settings such as ElongationThreshold=1.2."""
    tear = mgm.vtkMGMTear()
    tear.SetInputConnection(chain.motion.GetOutputPort())
    tear.SetSourceConnection(particles.GetOutputPort())
    for name, value in settings.items():
        getattr(tear, "Set" + name)(value)
    return tear


def at(tear, time):
    """The torn mesh and the fragments' surfaces at a time."""
    tear.UpdateTimeStep(time)
    return tear.GetOutput(), tear.GetOutputDataObject(1)


class Errors:
    """Collects the vtkErrorMacro messages of the algorithms it watches."""

    def __init__(self, *algorithms):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(_obj, _event, message):
            self.messages.append(message)

        self._callback = on_error
        for algorithm in algorithms:
            algorithm.AddObserver("ErrorEvent", on_error)
            algorithm.GetExecutive().AddObserver("ErrorEvent", on_error)

    def text(self):
        return "\n".join(self.messages)


def inside_beam(generator, n):
    """n random points inside Data/beam.vtu's box [0,10] x [-1,1] x [-1,1]."""
    return generator.uniform([0.0, -1.0, -1.0], [10.0, 1.0, 1.0], size=(n, 3))


def nearest(points, particles, k):
    """Indices of the k nearest particles of each point (ties: lower index) and distances."""
    d = numpy.linalg.norm(points[:, None, :] - particles[None, :, :], axis=2)
    order = numpy.argsort(d, axis=1, kind="stable")[:, :k]
    return order, numpy.take_along_axis(d, order, axis=1)


class Motion(VTKPythonAlgorithmBase):
    """A temporal particle source from arrays: positions[f] (n x 3) at times[f], with
    ParticleId, and optional broken links [(a, b, time)] as the `BrokenLinks` field array."""

    def __init__(self, times, positions, ids=None, broken_links=()):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1, outputType="vtkPolyData")
        self.times = [float(t) for t in times]
        self.positions = [numpy.asarray(p, dtype=float) for p in positions]
        self.ids = numpy.arange(len(self.positions[0])) if ids is None else numpy.asarray(ids)
        self.broken_links = [tuple(map(float, link)) for link in broken_links]

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_STEPS(), self.times, len(self.times))
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [self.times[0], self.times[-1]], 2)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        t = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) if info.Has(
            vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) else self.times[0]
        frame = max(i for i, s in enumerate(self.times) if s <= t + 1e-12) if t >= self.times[0] else 0
        output = vtkPolyData.GetData(outInfo)
        points = vtkPoints()
        points.SetData(numpy_support.numpy_to_vtk(self.positions[frame], deep=1))
        output.SetPoints(points)
        ids = numpy_support.numpy_to_vtkIdTypeArray(self.ids.astype(numpy.int64), deep=1)
        ids.SetName("ParticleId")
        output.GetPointData().AddArray(ids)
        links = [link for link in self.broken_links if link[2] <= self.times[frame]]
        array = numpy_support.numpy_to_vtk(numpy.array(links, dtype=float).reshape(-1, 3), deep=1)
        array.SetName("BrokenLinks")
        output.GetFieldData().AddArray(array)
        output.GetInformation().Set(output.DATA_TIME_STEP(), self.times[frame])
        return 1
