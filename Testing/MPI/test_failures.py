# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (mpirun -np N pvbatch --mpi [--symmetric], from CTest with a time limit): a
failure on one rank ends the step on every rank, with one message on rank 0 naming the
rank and the cause, and no rank left waiting; the next update, with the fault removed,
gives exactly a fresh pipeline's result.

The faults, each on one rank only (rank 1, or the last): a NaN point in its piece of the
mesh (geometric and topological floods, the tear, MGM Mapping with PKA05 and MHHR07), NaN
particles, one particle fewer, a NaN particle at a later time (the motion map fails there;
then the pieces are gathered), an empty first or last piece under MHTG05 (Inside Volume
over pieces: it runs). In symmetric mode (every rank runs this script) also: an abort of
the flood or of the tear requested on one rank (reported as an abort, nothing
downstream), another preset set on one rank, and an allocation refused on one rank
(its memory limit lowered).

    mpirun -np 2 pvbatch --mpi [--symmetric] Testing/MPI/test_failures.py   (MGM_PLUGIN, MGM_SOURCE_DIR set)
"""
import os
import sys

from paraview import servermanager
from paraview.simple import Delete, LoadPlugin, ProgrammableFilter, RedistributeDataSet, UpdatePipeline, \
    XMLUnstructuredGridReader
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkParallelCore import vtkMultiProcessController
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from pv_testing import SOURCE, check, gather, mpi_ranks  # noqa: E402

BEAM, MOTION = os.path.join(SOURCE, "Data", "beam.vtu"), os.path.join(SOURCE, "Data", "beam-motion.csv")
SYMMETRIC = "--symmetric" in sys.argv or os.environ.get("MGM_SYMMETRIC") == "1"
ME = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()

# a ProgrammableFilter's script: the input as it is, but on rank RANK the fault FAULT
FAULTY = """
import math
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkParallelCore import vtkMultiProcessController
data, out = self.GetInputDataObject(0, 0), self.GetOutputDataObject(0)
out.ShallowCopy(data)
me = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()
t = data.GetInformation().Get(data.DATA_TIME_STEP()) if data.GetInformation().Has(data.DATA_TIME_STEP()) else 0.0
if me == {rank} and data.GetNumberOfPoints() > 0 and t >= {after}:
    fault = "{fault}"
    if fault == "empty":
        out.Initialize()
    elif fault == "fewer":
        from vtkmodules.vtkFiltersCore import vtkThresholdPoints
        out.DeepCopy(data)
        ids = out.GetPoints()
        points = vtkPoints()
        points.DeepCopy(ids)
        points.SetNumberOfPoints(ids.GetNumberOfPoints() - 1)
        out.SetPoints(points)
        for a in range(out.GetPointData().GetNumberOfArrays()):
            out.GetPointData().GetArray(a).SetNumberOfTuples(points.GetNumberOfPoints())
        if out.GetVerts():
            from vtkmodules.vtkCommonDataModel import vtkCellArray
            verts = vtkCellArray()
            for i in range(points.GetNumberOfPoints()):
                verts.InsertNextCell(1, [i])
            out.SetVerts(verts)
    else:
        points = vtkPoints()
        points.DeepCopy(data.GetPoints())
        points.SetPoint(0, math.nan, math.nan, math.nan)
        out.SetPoints(points)
"""


def faulty(proxy, fault, rank, after=0.0):
    return ProgrammableFilter(Input=proxy, Script=FAULTY.format(rank=rank, fault=fault, after=after))


def heal(fault_filter):
    """The same filter, now passing its input as it is."""
    fault_filter.Script = "self.GetOutputDataObject(0).ShallowCopy(self.GetInputDataObject(0, 0))"


def points(grid):
    """The output's points, sorted (a set: the pieces' order differs from one process's)."""
    if grid.GetNumberOfPoints() == 0:
        return []
    return sorted(map(tuple, numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).round(9).tolist()))


class Messages:
    """The error text printed on this rank while the block runs."""

    def __enter__(self):
        self.window = vtkStringOutputWindow()
        self.console = vtkOutputWindow.GetInstance()
        vtkOutputWindow.SetInstance(self.window)
        return self

    def __exit__(self, *exc):
        vtkOutputWindow.SetInstance(self.console)
        self.text = self.window.GetOutput()


def chain(mesh, particles, kind):
    """The stages of a case on `mesh` and `particles`; the last one's proxy."""
    if kind.startswith("mapping:"):
        return MGMMapping(Input=mesh, Particles=particles, Preset=kind.split(":", 1)[1])  # noqa: F821
    metric = "Geometric" if kind == "geometric" else "Topological"
    flood = MGMFlood(Input=mesh, Particles=particles, Metric=metric)  # noqa: F821
    motion = MGMMotionMap(Input=MGMFilter(Input=flood, Particles=particles), Particles=particles)  # noqa: F821
    return MGMTear(Input=motion, Particles=particles) if kind == "tear" else motion  # noqa: F821


def run_case(name, kind, fault, on_mesh, rank, after=0.0, gathered_check=True):
    """One fault on one rank: every rank stops at that step, rank 0 says which rank and why;
    healed, the chain gives what a chain without the fault gives."""
    reader = XMLUnstructuredGridReader(FileName=[BEAM])
    mesh = RedistributeDataSet(Input=reader)
    particles = MGMParticleReader(FileName=MOTION)  # noqa: F821
    fault_filter = faulty(mesh if on_mesh else particles, fault, rank, after)
    last = chain(fault_filter if on_mesh else mesh, particles if on_mesh else fault_filter, kind)
    end = particles.TimestepValues[-1]
    with Messages() as told:
        UpdatePipeline(time=end, proxy=last)
    output = gather(last)
    if ME == 0:
        check(output.GetNumberOfPoints() == 0,
              "%s: the step went on (%d points gathered)" % (name, output.GetNumberOfPoints()))
        check("process %d of" % rank in told.text,
              "%s: rank 0's message does not name process %d:\n%s" % (name, rank, told.text[-2000:]))
        first = [line for line in told.text.splitlines() if "process %d of" % rank in line][0]
    heal(fault_filter)
    UpdatePipeline(time=end, proxy=last)
    healed = gather(last)
    clean = chain(mesh, particles, kind)
    UpdatePipeline(time=end, proxy=clean)
    expected = gather(clean)
    if ME == 0:
        check(healed.GetNumberOfPoints() > 0 and points(healed) == points(expected),
              "%s: healed, %d points, a fresh chain %d" % (
                  name, healed.GetNumberOfPoints(), expected.GetNumberOfPoints()))
        print("%s: every rank stopped; rank 0: %s" % (name, first.strip()[:160]))
    for proxy in (clean, last, fault_filter, particles, mesh, reader):
        pass  # (kept: deleting ParaView proxies of a chain one by one is slow and not the point)


def run_empty_piece(name, rank):
    """MHTG05 (Inside Volume over pieces) with rank `rank`'s piece empty: it runs, and its
    points are those of one process's mapping of the same cells (their points merged)."""
    reader = XMLUnstructuredGridReader(FileName=[BEAM])
    mesh = faulty(RedistributeDataSet(Input=reader), "empty", rank)
    particles = MGMParticleReader(FileName=MOTION)  # noqa: F821
    mapping = MGMMapping(Input=mesh, Particles=particles, Preset="MHTG05")  # noqa: F821
    end = particles.TimestepValues[-1]
    with Messages() as told:
        UpdatePipeline(time=end, proxy=mapping)
    output, whole = gather(mapping), gather(mesh)
    if ME == 0:
        check("ERROR" not in told.text, "%s: an error:\n%s" % (name, told.text[-2000:]))
        import mgm
        from vtkmodules.vtkFiltersCore import vtkStaticCleanUnstructuredGrid
        merged = vtkStaticCleanUnstructuredGrid()  # the pieces' shared points once
        merged.SetInputData(whole)
        one = mgm.vtkMGMMapping()
        one.SetInputConnection(0, merged.GetOutputPort())
        motion = mgm.vtkMGMParticleReader()
        motion.SetFileName(MOTION)
        one.SetInputConnection(1, motion.GetOutputPort())
        one.SetPreset("MHTG05")
        check(one.UpdateTimeStep(end), "%s: the one-process mapping failed" % name)
        check(output.GetNumberOfPoints() > 0 and set(points(output)) == set(points(one.GetOutput())),
              "%s: %d points over the pieces, one process %d" % (
                  name, output.GetNumberOfPoints(), one.GetOutput().GetNumberOfPoints()))
        print("%s: runs, = one process (%d points)" % (name, output.GetNumberOfPoints()))


def run_abort(name, stage_name, rank):
    """Symmetric: rank `rank` asks its `stage_name` stage to abort at its first progress
    event: every rank stops, as an abort (no error, nothing reported downstream); the next
    update gives a fresh pipeline's result."""
    reader = XMLUnstructuredGridReader(FileName=[BEAM])
    mesh = RedistributeDataSet(Input=reader)
    particles = MGMParticleReader(FileName=MOTION)  # noqa: F821
    last = chain(mesh, particles, "tear")
    stage = {"tear": last}
    stage["motion"] = last.Input
    stage["filter"] = stage["motion"].Input
    stage["flood"] = stage["filter"].Input
    target = stage[stage_name].GetClientSideObject()
    observer, asked = None, []

    def abort_once(caller, event):
        if not asked:  # a user's press of the button: once
            asked.append(True)
            caller.AbortExecuteOn()
    if ME == rank:
        observer = target.AddObserver("ProgressEvent", abort_once)
    end = particles.TimestepValues[-1]
    # the tear's first execution, as the abort left it (ParaView updates the tear's second
    # output port next, which computes again: an aborted stage is stale)
    ends = []
    tear = last.GetClientSideObject()
    watch = tear.AddObserver("EndEvent", lambda caller, event: ends.append(
        caller.GetOutputDataObject(0).GetNumberOfPoints()))
    with Messages() as told:
        UpdatePipeline(time=end, proxy=last)
    tear.RemoveObserver(watch)
    check(ends and ends[0] == 0, "%s: rank %d went on (%s points)" % (name, ME, ends[:1]))
    if observer is not None:
        target.RemoveObserver(observer)
    check("ERROR" not in told.text, "%s: rank %d reported an error for an abort:\n%s" % (name, ME, told.text[-2000:]))
    UpdatePipeline(time=end, proxy=last)
    again = gather(last)
    clean = chain(mesh, particles, "tear")
    UpdatePipeline(time=end, proxy=clean)
    expected = gather(clean)
    if ME == 0:
        check(again.GetNumberOfPoints() > 0 and points(again) == points(expected),
              "%s: after the abort, %d points, a fresh chain %d" % (
                  name, again.GetNumberOfPoints(), expected.GetNumberOfPoints()))
        print("%s: every rank stopped, no error; the next update = a fresh chain" % name)


def run_other_preset(name, rank):
    """Symmetric: rank `rank` sets another preset than the others: no rank waits, rank 0 says
    that the processes differ."""
    reader = XMLUnstructuredGridReader(FileName=[BEAM])
    mesh = RedistributeDataSet(Input=reader)
    particles = MGMParticleReader(FileName=MOTION)  # noqa: F821
    mapping = MGMMapping(Input=mesh, Particles=particles, Preset="MHHR07" if ME == rank else "PKA05")  # noqa: F821
    end = particles.TimestepValues[-1]
    with Messages() as told:
        UpdatePipeline(time=end, proxy=mapping)
    if ME == 0:
        check("different" in told.text, "%s: rank 0 did not say that the processes differ:\n%s" % (
            name, told.text[-2000:]))
        first = [line for line in told.text.splitlines() if "different" in line][0]
        print("%s: every rank stopped; rank 0: %s" % (name, first.strip()[:160]))


def run_memory_limit(name, rank):
    """Symmetric: rank `rank` allows a few bytes per allocation (MGM_MEMORY_LIMIT_MIB): its
    flood's K-best lists are refused there, every rank stops, rank 0 names the rank; with
    the limit back, the next update is a fresh one."""
    reader = XMLUnstructuredGridReader(FileName=[BEAM])
    mesh = RedistributeDataSet(Input=reader)
    particles = MGMParticleReader(FileName=MOTION)  # noqa: F821
    last = chain(mesh, particles, "topological")
    end = particles.TimestepValues[-1]
    if ME == rank:
        os.environ["MGM_MEMORY_LIMIT_MIB"] = "0.0001"
    with Messages() as told:
        UpdatePipeline(time=end, proxy=last)
    os.environ.pop("MGM_MEMORY_LIMIT_MIB", None)
    stopped = last.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints()
    check(stopped == 0, "%s: rank %d went on" % (name, ME))
    last.Input.Input.Metric = "Topological"  # (unchanged: a new update of the same chain)
    last.Input.Input.GetClientSideObject().Modified()
    UpdatePipeline(time=end, proxy=last)
    check(last.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints() > 0,
          "%s: rank %d, with the limit back, gives nothing" % (name, ME))
    if ME == 0:
        check("process %d of" % rank in told.text, "%s: rank 0 does not name process %d:\n%s" % (
            name, rank, told.text[-2000:]))
        first = [line for line in told.text.splitlines() if "process %d of" % rank in line][0]
        print("%s: every rank stopped; rank 0: %s" % (name, first.strip()[:160]))


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    ranks = mpi_ranks()
    check(ranks > 1, "run on 2 ranks or more")
    last = ranks - 1
    run_case("NaN mesh point, geometric flood", "geometric", "nan", True, 1)
    run_case("NaN mesh point, topological flood", "topological", "nan", True, last)
    run_case("NaN mesh point, tear", "tear", "nan", True, 1)
    run_case("NaN mesh point, MGM Mapping PKA05", "mapping:PKA05", "nan", True, last)
    run_case("NaN mesh point, MGM Mapping MHHR07", "mapping:MHHR07", "nan", True, 1)
    run_case("NaN particles", "topological", "nan", False, 1)
    run_case("one particle fewer", "topological", "fewer", False, last)
    run_case("NaN particle at a later time, motion map, gathered", "topological", "nan", False, 1, after=0.5)
    run_empty_piece("MHTG05, empty first piece", 0)
    run_empty_piece("MHTG05, empty last piece", last)
    if SYMMETRIC:
        run_abort("abort of the flood on one rank", "flood", 1)
        run_abort("abort of the tear on one rank", "tear", last)
        run_other_preset("another preset on one rank", 1)
        run_memory_limit("an allocation refused on one rank", last)
    print("MPI, %d ranks%s: a failure on one rank stops every rank, said once by rank 0" % (
        ranks, ", symmetric" if SYMMETRIC else ""))


if __name__ == "__main__":
    main()
