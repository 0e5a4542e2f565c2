# SPDX-License-Identifier: GPL-3.0-or-later
"""Helper of test_tear.test_the_same_output_on_one_and_two_threads: tear the dragon on the
built-in twist with the OMP_NUM_THREADS of the environment, save the output to an .npz."""
import sys

import numpy
from mgm_testing import Chain, point_array, points_of, read_mesh
from vtkmodules.util import numpy_support

import mgm

dragon = read_mesh("dragon.vtu")
s = mgm.vtkMGMMassInteractionSource()
s.SetScenarioToTwist()
s.SetNetworkToLattice()
bounds = dragon.GetOutput().GetBounds()
s.SetLatticeSpacing(max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]) / 10)
s.SetInputConnection(dragon.GetOutputPort())
chain = Chain(dragon, s, k=4, count=2, method="WeightedMean")
tear = mgm.vtkMGMTear()
tear.SetInputConnection(chain.motion.GetOutputPort())
tear.SetSourceConnection(s.GetOutputPort())
tear.SetElongationThreshold(1.05)
tear.UpdateTimeStep(mgm.time_steps(s)[-1])
out = tear.GetOutput()
numpy.savez(sys.argv[1],
            points=points_of(out),
            cells=numpy_support.vtk_to_numpy(out.GetCells().GetConnectivityArray()),
            ids=point_array(out, "MGM_ParticleIds"),
            events=numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("MGM_TearEvents")))
