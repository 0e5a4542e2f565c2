# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (mpirun -np N pvbatch --mpi, from CTest): a single-file mesh gives all its
cells to rank 0 and an empty piece to the others. Every stage works on such a piece (an
empty output, no error, no rank left waiting), and the gathered result equals the one of
one process (the same chain through `import mgm`, in this process), bit for bit.

    mpirun -np 2 pvbatch --mpi Testing/MPI/test_empty_pieces.py   (MGM_PLUGIN, MGM_SOURCE_DIR set)
"""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, UpdatePipeline, XMLUnstructuredGridReader
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from pv_testing import SOURCE, check  # noqa: E402

BEAM, MOTION = os.path.join(SOURCE, "Data", "beam.vtu"), os.path.join(SOURCE, "Data", "beam-motion.csv")


def points(data):
    p = data.GetPoints()
    return [p.GetPoint(i) for i in range(p.GetNumberOfPoints())]


def one_process(time, metric="Topological"):
    """The same chain, in this process only (no pieces)."""
    import mgm
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(BEAM)
    particles = mgm.vtkMGMParticleReader()
    particles.SetFileName(MOTION)
    stages = [mgm.vtkMGMFlood(), mgm.vtkMGMFilter(), mgm.vtkMGMMotionMap(), mgm.vtkMGMTear()]
    stages[0].SetInputConnection(mesh.GetOutputPort())
    for previous, stage in zip(stages, stages[1:]):
        stage.SetInputConnection(previous.GetOutputPort())
    for stage in stages:
        stage.SetSourceConnection(particles.GetOutputPort())
    getattr(stages[0], "SetMetricTo" + metric)()
    check(stages[-1].UpdateTimeStep(time), "the one-process chain failed")
    return stages[-1].GetOutput()


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    check(ranks > 1, "not under MPI: %d rank(s); run through mpirun -np N pvbatch --mpi" % ranks)
    mesh = XMLUnstructuredGridReader(FileName=[BEAM])
    particles = MGMParticleReader(FileName=MOTION)  # noqa: F821
    flood = MGMFlood(Input=mesh, Particles=particles, Metric="Topological")  # noqa: F821
    selection = MGMFilter(Input=flood, Particles=particles)  # noqa: F821
    motion = MGMMotionMap(Input=selection, Particles=particles)  # noqa: F821
    tear = MGMTear(Input=motion, Particles=particles)  # noqa: F821
    mapping = MGMMapping(Input=mesh, Particles=particles, Preset="Custom", Metric=1)  # noqa: F821
    # the geometric flood too (its numbering of a split mesh is collective: every rank runs)
    geometric = MGMFlood(Input=mesh, Particles=particles, Metric="Geometric")  # noqa: F821
    geometric_tear = MGMTear(Input=MGMMotionMap(Input=MGMFilter(Input=geometric, Particles=particles),  # noqa: F821
                                                Particles=particles), Particles=particles)
    end = particles.TimestepValues[-1]
    for proxy, metric in ((tear, "Topological"), (mapping, "Topological"), (geometric_tear, "Geometric")):
        expected = one_process(end, metric)
        UpdatePipeline(time=end, proxy=proxy)
        gathered = servermanager.Fetch(proxy)
        label = "%s (%s flood)" % (proxy.GetXMLLabel(), metric)
        check(gathered.GetNumberOfCells() == expected.GetNumberOfCells(), "%s: %d cells, one process %d" % (
            label, gathered.GetNumberOfCells(), expected.GetNumberOfCells()))
        check(points(gathered) == points(expected), "%s: the points differ from one process" % label)
    print("MPI, %d ranks: every stage on empty pieces, gathered = one process" % ranks)


if __name__ == "__main__":
    main()
