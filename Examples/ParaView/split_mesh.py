# SPDX-License-Identifier: GPL-3.0-or-later
"""pvbatch under MPI: the elephant split over the ranks, mapped as one process maps it.

    PV_PLUGIN_PATH=build/lib/paraview-plugins/MGMPlugin mpirun -np 2 pvbatch --mpi Examples/ParaView/split_mesh.py [--out DIR]

Reads the mesh once, spreads its cells over the ranks (RedistributeDataSet), numbers its
points and cells across them (Generate Global Ids: what the topological flood joins the
pieces by), and runs MGM Mapping with the preset PKA05 (topological flood, shape
matching) without tearing: each rank computes its piece; the floods trade the pieces'
borders so that the result is the whole mesh's. Writes the moved mesh at the motion's
middle frame as a parallel .pvtu (a .vtu per rank).
"""
import argparse
import os

from paraview import servermanager
from paraview.simple import (GenerateGlobalIds, MGMMapping, MGMParticleReader, RedistributeDataSet, SaveData,
                             UpdatePipeline, XMLUnstructuredGridReader)

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--mesh", default=os.path.join(SOURCE_DIR, "build", "Data", "elephant.vtu"))
parser.add_argument("--motion", default=os.path.join(SOURCE_DIR, "Data", "elephant-motion.csv"))
parser.add_argument("--out", default="out")
args = parser.parse_args()

mesh = GenerateGlobalIds(Input=RedistributeDataSet(Input=XMLUnstructuredGridReader(FileName=[args.mesh])))
particles = MGMParticleReader(FileName=args.motion)
mapping = MGMMapping(Input=mesh, Particles=particles, Preset="PKA05", Tear=0)
t = particles.TimestepValues[len(particles.TimestepValues) // 2]
UpdatePipeline(time=t, proxy=mapping)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
os.makedirs(args.out, exist_ok=True)
out = os.path.join(args.out, "elephant-split.pvtu")
SaveData(out, proxy=mapping)
print("split over %d ranks: %d cells mapped at t = %g, written to %s" % (
    ranks, mapping.GetDataInformation().GetNumberOfCells(), t, out))
