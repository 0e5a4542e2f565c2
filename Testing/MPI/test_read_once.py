# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (from CTest): rank 0 starts in one directory, the other ranks in another
(mpirun's -wdir per application), and the motion file is written in rank 0's only, named
by a relative path. MGM Particle Reader (ReadOnce, on in ParaView) reads it on rank 0 and
sends it to the others, which never open it: every rank's particles equal one process's
read of the file, at every time step, also as the particles of a flood over a split beam.

    mpirun -np 1 -wdir A pvbatch --mpi test_read_once.py : -np 1 -wdir B pvbatch --mpi test_read_once.py
"""
import os
import shutil
import sys

from paraview import servermanager
from paraview.simple import GenerateGlobalIds, LoadPlugin, RedistributeDataSet, UpdatePipeline, XMLUnstructuredGridReader
from vtkmodules.util import numpy_support
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from pv_testing import SOURCE, check, gather  # noqa: E402

BEAM, MOTION = os.path.join(SOURCE, "Data", "beam.vtu"), os.path.join(SOURCE, "Data", "beam-motion.csv")
HERE = "motion-of-rank-0.csv"  # in rank 0's working directory only


def one_process_frame(time):
    """The file read in this process only, at a time: (points, ids)."""
    import mgm
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(HERE)
    check(reader.UpdateTimeStep(time), "the one-process read failed")
    out = reader.GetOutput()
    return (numpy_support.vtk_to_numpy(out.GetPoints().GetData()).tolist(),
            numpy_support.vtk_to_numpy(out.GetPointData().GetArray("ParticleId")).tolist())


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    check(ranks > 1, "not under MPI: %d rank(s); run through mpirun" % ranks)
    shutil.copyfile(MOTION, HERE)
    particles = MGMParticleReader(FileName=HERE)  # noqa: F821
    check(particles.ReadOnce == 1, "ReadOnce is off in ParaView")
    spread = GenerateGlobalIds(Input=RedistributeDataSet(Input=XMLUnstructuredGridReader(FileName=[BEAM])))
    flood = MGMFlood(Input=spread, Particles=particles, Metric="Topological")  # noqa: F821
    times = particles.TimestepValues
    check(len(times) > 1, "no time steps")
    for t in times:
        UpdatePipeline(time=t, proxy=flood)  # the flood asks for pieces: each rank its particles
        UpdatePipeline(time=t, proxy=particles)
        points, ids = one_process_frame(t)
        everyone = gather(particles)
        n = len(ids)
        check(everyone.GetNumberOfPoints() == ranks * n,
              "t = %g: %d particles over %d ranks, %d expected on each (a rank that could not read "
              "the file got none)" % (t, everyone.GetNumberOfPoints(), ranks, n))
        got = numpy_support.vtk_to_numpy(everyone.GetPoints().GetData()).tolist()
        got_ids = numpy_support.vtk_to_numpy(everyone.GetPointData().GetArray("ParticleId")).tolist()
        for r in range(ranks):
            check(got[r * n:(r + 1) * n] == points and got_ids[r * n:(r + 1) * n] == ids,
                  "t = %g: rank %d's particles differ from the file's" % (t, r))
    print("MPI, %d ranks: the motion read once on rank 0, every rank's particles = the file's" % ranks)


if __name__ == "__main__":
    main()
