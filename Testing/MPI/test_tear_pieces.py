# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (mpirun -np N pvbatch --mpi, from CTest): the beam numbered (GenerateGlobalIds)
and spread over the ranks (RedistributeDataSet), pulled apart by the built-in model, torn
by MGM Tear, and by MGM Mapping with its tear: the torn mesh, gathered, equals one
process's (the same chain through `import mgm`, in this process) as a set of cells (type,
centroid, volume within 1e-9), every cell in the same fragment (MGM_Fragment), and the
points a tear added numbered once across the ranks (GlobalIds); also with a layer of ghost
cells around each piece (GhostCellsGenerator), which the tear leaves out. No process gathers
the mesh: each tears its own piece, and a step without a new tear trades a few hundred bytes
per process (its BytesExchanged), whatever the mesh's size; a step that tears trades the
regions its tears visit.
A mesh split without global ids is numbered by the topological flood, and the tear joins
the pieces by those; after a geometric flood the tear says what to add.

    mpirun -np 2 pvbatch --mpi Testing/MPI/test_tear_pieces.py   (MGM_PLUGIN, MGM_SOURCE_DIR set)
"""
import os
import sys

from paraview.simple import (GenerateGlobalIds, GhostCellsGenerator, LoadPlugin, ProgrammableFilter, RedistributeDataSet,
                             UpdatePipeline, XMLUnstructuredGridReader)
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from pv_testing import SOURCE, check, gather, mpi_ranks  # noqa: E402

BEAM = os.path.join(SOURCE, "Data", "beam.vtu")
TEAR = dict(ElongationThreshold=1.1)  # the events of Figure 9's middle panel


def cells(grid):
    """Per cell (type, centroid and volume, rounded), and its MGM_Fragment, sorted."""
    sizes = vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.Update()
    volume = numpy_support.vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume"))
    fragment = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("MGM_Fragment"))
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData())
    rows = []
    for c in range(grid.GetNumberOfCells()):
        ids = [grid.GetCell(c).GetPointId(k) for k in range(grid.GetCell(c).GetNumberOfPoints())]
        centre = points[ids].mean(axis=0)
        rows.append((grid.GetCellType(c), tuple(round(float(x), 9) for x in centre), round(float(volume[c]), 9),
                     int(fragment[c])))
    return sorted(rows)


def one_process(time, mapping):
    """The same chain on the whole beam, in this process only (no pieces)."""
    import mgm
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(BEAM)
    model = mgm.vtkMGMMassInteractionSource()
    model.SetScenarioToPullApart()
    if mapping:
        stage = mgm.vtkMGMMapping()
        stage.SetInputConnection(0, mesh.GetOutputPort())
        stage.SetInputConnection(1, model.GetOutputPort())
        stage.SetPreset("ACF07-SOFA")
        stages = [stage]
    else:
        stages = [mgm.vtkMGMFlood(), mgm.vtkMGMFilter(), mgm.vtkMGMMotionMap(), mgm.vtkMGMTear()]
        stages[0].SetInputConnection(mesh.GetOutputPort())
        for previous, stage in zip(stages, stages[1:]):
            stage.SetInputConnection(previous.GetOutputPort())
        for stage in stages:
            stage.SetSourceConnection(model.GetOutputPort())
        stages[0].SetMaximumNumberOfParticles(4)
        stages[0].SetMetricToTopological()
        for name, value in TEAR.items():
            getattr(stages[-1], "Set" + name)(value)
    check(stages[-1].UpdateTimeStep(time), "the one-process chain failed")
    return stages[-1].GetOutput(), (mesh, model, stages)


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    ranks = mpi_ranks()
    spread = RedistributeDataSet(Input=GenerateGlobalIds(Input=XMLUnstructuredGridReader(FileName=[BEAM])))
    ghosted = GhostCellsGenerator(Input=spread, BuildIfRequired=0, MinimumNumberOfGhosts=1)
    model = MGMMassInteraction(Scenario=1)  # noqa: F821  (Pull Apart)

    def tear_of(mesh):
        flood = MGMFlood(Input=mesh, Particles=model, Metric="Topological", MaximumNumberOfParticles=4)  # noqa: F821
        motion = MGMMotionMap(Input=MGMFilter(Input=flood, Particles=model), Particles=model)  # noqa: F821
        return MGMTear(Input=motion, Particles=model, **TEAR)  # noqa: F821

    tear = tear_of(spread)
    mapping = MGMMapping(Input=spread, Particles=model, Preset="ACF07-SOFA")  # noqa: F821
    times = model.TimestepValues
    # with ghost cells; on 3 ranks ParaView 5.11's generator copies some ghost points twice
    # into one piece (two points of one global id, at one position): the stages take them as one
    # and without global ids: the topological flood numbers the pieces, the tear joins them by those
    bare = RedistributeDataSet(Input=XMLUnstructuredGridReader(FileName=[BEAM]))
    # and a geometric flood (MGM Mapping's preset) numbers them too
    mappings = (mapping, MGMMapping(Input=bare, Particles=model, Preset="ACF07-SOFA"))  # noqa: F821
    cases = [("MGM Tear", tear), ("MGM Mapping", mappings[0]), ("MGM Tear with ghost cells", tear_of(ghosted)),
             ("MGM Tear, ids by the flood", tear_of(bare)), ("MGM Mapping, ids by the geometric flood", mappings[1])]
    for name, proxy in cases:
        for t in (times[len(times) // 2], times[-1]):
            UpdatePipeline(time=t, proxy=proxy)
            gathered = gather(proxy)
            expected, keep = one_process(t, proxy in mappings)
            if "ghost" in name:
                ghosts = gather(ghosted).GetCellData().GetArray("vtkGhostType")
                check(ranks == 1 or (ghosts and max(ghosts.GetRange()) > 0), "GhostCellsGenerator made no ghost cell")
            got, want = cells(gathered), cells(expected)
            check(len(got) == len(want), "%s, t = %g: %d cells over %d ranks, one process %d"
                  % (name, t, len(got), ranks, len(want)))
            fragments = len({row[3] for row in want})
            check(fragments >= 2 or t != times[-1], "%s: the beam does not tear (a weak test)" % name)
            for g, w in zip(got, want):
                check(g[:3] == w[:3], "%s, t = %g: the cells differ from one process's: %s against %s" % (name, t, g, w))
                check(g[3] == w[3], "%s, t = %g: a cell in fragment %d, one process's in %d" % (name, t, g[3], w[3]))
            if ranks > 1:  # (on one process the torn mesh carries no global point ids: no pieces to join)
                ids = numpy_support.vtk_to_numpy(gathered.GetPointData().GetGlobalIds())
                points = numpy_support.vtk_to_numpy(gathered.GetPoints().GetData())
                by_id = {}
                for i, x in zip(ids.tolist(), points.tolist()):
                    check(by_id.setdefault(i, x) == x, "%s: global point id %d names two points" % (name, i))
            if proxy not in mappings:  # a step without a new tear trades no mesh data
                received = proxy.GetClientSideObject().GetBytesExchanged()
                points = gather(proxy.Input).GetNumberOfPoints()  # the pieces' points, shared ones repeated
                check((ranks == 1) == (received == 0), "%s: rank 0 received %d bytes on %d ranks" % (name, received, ranks))
                if t == times[-1]:  # (the tears are over by then)
                    check(received <= 1024 * ranks and received < 8 * points, "%s: rank 0 received %d bytes for a "
                          "step without a tear (%d points)" % (name, received, points))
                print("%s, t = %g: rank 0 received %d bytes for the last step" % (name, t, received))
            print("%s, t = %g: %d ranks, %d cells in %d fragments = one process" % (name, t, ranks, len(got), fragments))
    if ranks > 1:  # the ids removed between the motion map and the tear: the tear says what to add
        console = vtkOutputWindow.GetInstance()
        messages = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(messages)
        motion = tear.Input
        stripped = ProgrammableFilter(Input=motion, CopyArrays=1, Script=(
            "self.GetOutput().GetPointData().RemoveArray(self.GetOutput().GetPointData().GetGlobalIds().GetName())"))
        UpdatePipeline(time=times[-1], proxy=MGMTear(Input=stripped, Particles=model, **TEAR))  # noqa: F821
        vtkOutputWindow.SetInstance(console)
        check("no global point ids" in messages.GetOutput() and "GenerateGlobalIds" in messages.GetOutput(),
              "no clear error for the tear of a split mesh without global ids:\n" + messages.GetOutput())
        print("MGM Tear of a split mesh whose ids were removed: the tear says what to add")
    print("MPI, %d ranks: the tear over the pieces = one process" % ranks)


if __name__ == "__main__":
    main()
