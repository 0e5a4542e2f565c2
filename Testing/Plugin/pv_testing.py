# SPDX-License-Identifier: GPL-3.0-or-later
"""What the pvpython / pvbatch tests share: the source directory and a check that fails
the script with its message."""
import os
import sys

SOURCE = os.environ.get("MGM_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def check(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)


def data(name):
    """A committed file of Data/."""
    return os.path.join(SOURCE, "Data", name)


def gather(proxy):
    """Every rank's piece of `proxy`'s output, appended on rank 0 (servermanager.Fetch alone
    brings rank 0's piece only in ParaView 5.11: its data information's IsA is false)."""
    from paraview import servermanager
    reducer = servermanager.filters.ReductionFilter(Input=proxy, PostGatherHelperName="vtkAppendFilter")
    return servermanager.Fetch(reducer, 0)


def mpi_ranks():
    """The number of MPI ranks of this pvbatch --mpi run, 1 included; fails the script when
    it does not run under MPI (a plain pvbatch, or pvbatch without --mpi)."""
    from paraview import servermanager
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    controller = vtkMultiProcessController.GetGlobalController()
    check(controller is not None and controller.IsA("vtkMPIController"),
          "not under MPI: run through mpirun -np N pvbatch --mpi")
    return servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
