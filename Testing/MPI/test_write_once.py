# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (from CTest), the script on every rank (pvbatch --symmetric): rank 0 starts in
one directory, the other ranks in another (mpirun's -wdir per application). Every rank
runs the built-in model and vtkMGMParticleWriter on a relative file name: the file is
written once, by rank 0 (the other directory stays empty), every rank's Write() returns
success, and the file holds the whole motion (read back equal to the model's frames).

    mpirun -np 1 -wdir A pvbatch --mpi --symmetric test_write_once.py : -np 1 -wdir B pvbatch --mpi --symmetric test_write_once.py
"""
import os
import sys

import mgm
from vtkmodules.util import numpy_support
from vtkmodules.vtkParallelCore import vtkMultiProcessController

NAME = "written-once.csv"


def fail(message):
    print("FAIL: " + message)
    sys.stdout.flush()
    sys.exit(1)


def main():
    controller = vtkMultiProcessController.GetGlobalController()
    ranks, rank = controller.GetNumberOfProcesses(), controller.GetLocalProcessId()
    if ranks < 2:
        fail("not under MPI: %d rank(s); run through mpirun" % ranks)
    if os.path.exists(NAME):
        os.remove(NAME)
    controller.Barrier()
    model = mgm.vtkMGMMassInteractionSource()
    model.SetScenarioToPullApart()
    model.SetNumberOfOutputs(8)
    writer = mgm.vtkMGMParticleWriter()
    writer.SetInputConnection(model.GetOutputPort())
    writer.SetFileName(NAME)
    if writer.Write() != 1:
        fail("rank %d: Write() failed" % rank)
    controller.Barrier()
    if rank != 0:
        if os.path.exists(NAME):
            fail("rank %d wrote %s too" % (rank, NAME))
        return
    if not os.path.exists(NAME):
        fail("rank 0 wrote no %s" % NAME)
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(NAME)
    times = mgm.time_steps(model)
    for t in times:
        model.UpdateTimeStep(t)
        reader.UpdateTimeStep(t)
        expected = numpy_support.vtk_to_numpy(model.GetOutput().GetPoints().GetData())
        got = numpy_support.vtk_to_numpy(reader.GetOutput().GetPoints().GetData())
        if got.shape != expected.shape or (got != expected).any():
            fail("t = %g: the file's particles differ from the model's" % t)
    print("MPI, %d ranks: the motion written once, by rank 0, = the model's %d frames" % (ranks, len(times)))


if __name__ == "__main__":
    main()
