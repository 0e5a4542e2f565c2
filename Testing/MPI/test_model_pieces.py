# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (mpirun -np N pvbatch --mpi, from CTest): the built-in model (MGM Mass
Interaction In Mesh) shaped by the elephant distributed over the ranks (RedistributeDataSet):
the first rank gathers the pieces, simulates once, and every rank gets its motion. Each
rank's particles (positions, velocities, intact links, broken links) equal those of one
process on the whole mesh (the same source through `import mgm`, in this process), bit for
bit, at the first and the last time; then the chain that the model drives (flood, filter,
motion map over the pieces) moves every vertex where one process moves it.

    mpirun -np 2 pvbatch --mpi Testing/MPI/test_model_pieces.py   (MGM_PLUGIN, MGM_SOURCE_DIR, MGM_BUILD_DIR set)
"""
import os
import sys

from paraview.simple import GenerateGlobalIds, LoadPlugin, RedistributeDataSet, UpdatePipeline, XMLUnstructuredGridReader
from vtkmodules.util import numpy_support
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from pv_testing import SOURCE, check, gather, mpi_ranks  # noqa: E402

BUILD = os.environ.get("MGM_BUILD_DIR", os.path.join(SOURCE, "build"))
ELEPHANT = os.path.join(BUILD, "Data", "elephant.vtu")
# a sampled network with brittle links, dropped onto a floor: links break, so BrokenLinks is not empty
# (pvpython property names, the VTK setters' suffixes too)
MODEL = dict(Network=1, NumberOfSamples=60, NumberOfNeighbors=6, Scenario=2, BreakingElongation=0.02, NumberOfOutputs=12,
             StepsPerOutput=40)


def one_process_model():
    """(the whole mesh's reader, the model on it), in this process only (no pieces)."""
    import mgm
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(ELEPHANT)
    model = mgm.vtkMGMMassInteractionSource()
    model.SetInputConnection(mesh.GetOutputPort())
    for name, value in MODEL.items():
        getattr(model, "Set" + name)(value)
    return mesh, model


def one_process(time):
    """The model's particles at a time, in this process only."""
    _, model = one_process_model()
    check(model.UpdateTimeStep(time), "the one-process model failed")
    return model.GetOutput()


def arrays(particles, first, count):
    """(points, velocities, ids) of `count` particles from `first`, as lists."""
    def rows(array):
        values = numpy_support.vtk_to_numpy(array)
        return values[first:first + count].tolist()
    return (rows(particles.GetPoints().GetData()), rows(particles.GetPointData().GetArray("Velocity")),
            rows(particles.GetPointData().GetArray("ParticleId")))


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    ranks = mpi_ranks()
    spread = RedistributeDataSet(Input=XMLUnstructuredGridReader(FileName=[ELEPHANT]))
    model = MGMMassInteractionInMesh(Input=spread, **MODEL)  # noqa: F821
    times = model.TimestepValues
    for t in (times[0], times[-1]):
        UpdatePipeline(time=t, proxy=model)
        expected = one_process(t)
        n = expected.GetNumberOfPoints()
        check(n == 60, "the one-process model has %d particles" % n)
        everyone = gather(model)  # each rank's particles, one after the other
        check(everyone.GetNumberOfPoints() == ranks * n,
              "t = %g: %d particles over %d ranks, %d expected on each" % (t, everyone.GetNumberOfPoints(), ranks, n))
        want = arrays(expected, 0, n)
        for r in range(ranks):
            check(arrays(everyone, r * n, n) == want,
                  "t = %g: the particles of rank %d differ from one process's (each rank must get the first "
                  "rank's simulation of the whole mesh)" % (t, r))
        # the intact links (line cells) on every rank, and the broken links (field data)
        check(everyone.GetNumberOfCells() == ranks * expected.GetNumberOfCells(),
              "t = %g: %d cells (masses and intact links) over %d ranks, %d expected on each"
              % (t, everyone.GetNumberOfCells(), ranks, expected.GetNumberOfCells()))
        local = model.GetClientSideObject().GetOutput()  # rank 0's (appended pieces lose field data)
        broken, want_broken = (d.GetFieldData().GetArray("BrokenLinks") for d in (local, expected))
        check(numpy_support.vtk_to_numpy(broken).tolist() == numpy_support.vtk_to_numpy(want_broken).tolist(),
              "t = %g: the broken links differ" % t)
        print("t = %g: %d ranks, every rank's %d particles = one process's (%d links broken)"
              % (t, ranks, n, want_broken.GetNumberOfTuples()))
    check(expected.GetFieldData().GetArray("BrokenLinks").GetNumberOfTuples() > 0, "no link broke: a weak test")

    # the chain the model drives, over the pieces: every vertex where one process moves it
    numbered = GenerateGlobalIds(Input=spread)
    flood = MGMFlood(Input=numbered, Particles=model, Metric="Topological")  # noqa: F821
    selection = MGMFilter(Input=flood, Particles=model)  # noqa: F821
    motion = MGMMotionMap(Input=selection, Particles=model, Method="Weighted Mean")  # noqa: F821
    UpdatePipeline(time=times[-1], proxy=motion)
    moved, rest = gather(motion), gather(numbered)
    import mgm
    mesh, source = one_process_model()
    stages = [mgm.vtkMGMFlood(), mgm.vtkMGMFilter(), mgm.vtkMGMMotionMap()]
    stages[0].SetInputConnection(mesh.GetOutputPort())
    for previous, stage in zip(stages, stages[1:]):
        stage.SetInputConnection(previous.GetOutputPort())
    for stage in stages:
        stage.SetSourceConnection(source.GetOutputPort())
    stages[0].SetMetricToTopological()
    stages[2].SetMethodToWeightedMean()
    check(stages[2].UpdateTimeStep(times[-1]), "the one-process chain failed")
    expected, whole = stages[2].GetOutput(), mesh.GetOutput()
    target = {tuple(round(c, 9) for c in whole.GetPoint(i)): expected.GetPoint(i) for i in range(whole.GetNumberOfPoints())}
    gids = rest.GetPointData().GetArray("GlobalPointIds")
    rest_of = {int(gids.GetValue(i)): tuple(round(c, 9) for c in rest.GetPoint(i)) for i in range(rest.GetNumberOfPoints())}
    moved_gids = moved.GetPointData().GetArray("GlobalPointIds")
    worst = max(max(abs(a - b) for a, b in zip(moved.GetPoint(i), target[rest_of[int(moved_gids.GetValue(i))]]))
                for i in range(moved.GetNumberOfPoints()))
    check(worst <= 1e-12, "the chain driven by the model: a vertex %g from one process's" % worst)
    print("MPI, %d ranks: the model simulated once for all ranks = one process" % ranks)


if __name__ == "__main__":
    main()
