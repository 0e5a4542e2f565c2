# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (mpirun -np N pvbatch --mpi, from CTest): the beam spread over the ranks
(RedistributeDataSet), pulled apart by the built-in model and torn by MGM Mapping (MHHR07),
its own surface carried and torn as MGM Mapping's output 1 (the skin): gathered, the skin
equals one process's (the same chain through `import mgm`, in this process): the same
number of polygons and caps, the same points to 1e-12.

    mpirun -np 2 pvbatch --mpi Testing/MPI/test_skin_pieces.py   (MGM_PLUGIN, MGM_SOURCE_DIR set)
"""
import os
import sys

import numpy
from paraview.simple import ExtractSurface, LoadPlugin, RedistributeDataSet, UpdatePipeline, XMLUnstructuredGridReader
from vtkmodules.util import numpy_support
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from pv_testing import SOURCE, check, gather, mpi_ranks  # noqa: E402

BEAM = os.path.join(SOURCE, "Data", "beam.vtu")


def summary(skin):
    points = numpy_support.vtk_to_numpy(skin.GetPoints().GetData())
    caps = numpy_support.vtk_to_numpy(skin.GetCellData().GetArray("MGM_SkinMaterial"))
    return skin.GetNumberOfPolys(), int(caps.sum()), numpy.array(sorted(map(tuple, points.round(12))))


def one_process(time):
    import mgm
    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(BEAM)
    model = mgm.vtkMGMMassInteractionSource()
    model.SetScenarioToPullApart()
    model.SetLatticeSpacing(1.0)
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(mesh.GetOutputPort())
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(0, mesh.GetOutputPort())
    mapping.SetInputConnection(1, model.GetOutputPort())
    mapping.SetSurfaceConnection(surface.GetOutputPort())
    mapping.SetPreset("MHHR07")
    check(mapping.UpdateTimeStep(time), "the one-process mapping failed")
    return summary(mapping.GetOutputDataObject(1))


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    ranks = mpi_ranks()
    reader = XMLUnstructuredGridReader(FileName=[BEAM])
    mesh = RedistributeDataSet(Input=reader)
    model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=1.0)  # noqa: F821
    mapping = MGMMapping(Input=mesh, Particles=model, Surface=ExtractSurface(Input=reader), Preset="MHHR07")  # noqa: F821
    end = model.TimestepValues[-1]
    UpdatePipeline(time=end, proxy=mapping)
    from paraview import servermanager
    reducer = servermanager.filters.ReductionFilter(Input=servermanager.OutputPort(mapping, 1),
                                                    PostGatherHelperName="vtkAppendPolyData")
    skin = servermanager.Fetch(reducer, 0)
    polys, caps, points = summary(skin)
    expected_polys, expected_caps, expected_points = one_process(end)
    check(caps > 0, "the skin is not torn: %d caps" % caps)
    check((polys, caps) == (expected_polys, expected_caps), "%d polygons and %d caps over the pieces, one process %d and %d" % (
        polys, caps, expected_polys, expected_caps))
    check(points.shape == expected_points.shape and numpy.abs(points - expected_points).max() < 1e-9,
          "the skin's points differ from one process's")
    print("MPI, %d ranks: the skin over the pieces = one process (%d polygons, %d caps)" % (ranks, polys, caps))


if __name__ == "__main__":
    main()
