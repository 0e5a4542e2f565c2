# SPDX-License-Identifier: GPL-3.0-or-later
"""Helper of test_the_same_result_on_one_and_two_threads: run floods and filters on the
elephant with the OMP_NUM_THREADS of the environment, save the arrays to an .npz."""
import sys

import numpy
from mgm_testing import data_file, particle_reader, point_array, read_mesh

import mgm

mesh = read_mesh("elephant.vtu")
particles = particle_reader(data_file("elephant-motion.csv"))
arrays = {}
for metric in ("Geometric", "Topological", "Hybrid"):
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(mesh.GetOutputPort())
    flood.SetSourceConnection(particles.GetOutputPort())
    getattr(flood, "SetMetricTo" + metric)()
    flood.SetMaximumNumberOfParticles(6)
    select = mgm.vtkMGMFilter()
    select.SetInputConnection(flood.GetOutputPort())
    select.SetModeToCount()
    select.SetCount(4)
    select.Update()
    for name in ("MGM_FloodIds", "MGM_FloodWeights", "MGM_ParticleIds", "MGM_Cluster"):
        arrays[metric + name] = point_array(select.GetOutput(), name)
numpy.savez(sys.argv[1], **arrays)
