# SPDX-License-Identifier: GPL-3.0-or-later
"""500 parameter changes through the whole chain (flood to tear), the mass source and
Tetrahedralize, good and bad settings in turn: the resident memory stays flat (nothing
leaks per execution, failed ones included)."""
import numpy
from mgm_testing import Chain, Errors, Motion, inside_beam, read_mesh, rng, tear_of
from vtkmodules.vtkFiltersCore import vtkCleanPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource

import mgm

CYCLES = 500


def resident_mib():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096 / 2 ** 20


def test_500_parameter_changes_keep_memory_flat():
    g = rng(2026)
    rest = inside_beam(g, 8)
    frames = [rest + g.normal(scale=0.05 * f, size=rest.shape) for f in range(3)]
    motion = Motion([0, 1, 2], frames)
    chain = Chain(read_mesh("beam.vtu"), motion)
    chain.motion.SetMethodToWeightedMean()
    tear = tear_of(chain, motion, ElongationThreshold=1.2)
    source = mgm.vtkMGMMassInteractionSource()
    source.SetScenarioToPullApart()
    source.SetNumberOfOutputs(4)
    sphere = vtkSphereSource()
    clean = vtkCleanPolyData()
    clean.SetInputConnection(sphere.GetOutputPort())
    tetrahedralize = mgm.vtkMGMTetrahedralize()
    tetrahedralize.SetInputConnection(clean.GetOutputPort())
    errors = Errors(chain.flood, chain.filter, chain.motion, tear, source, tetrahedralize)

    samples = []
    for cycle in range(CYCLES):
        bad = cycle % 5 == 4  # every fifth cycle a setting each stage refuses
        chain.flood.SetMaximumNumberOfParticles(2 + cycle % 4)
        chain.flood.SetCutoff(float("nan") if bad else -1.0)
        tear.SetElongationThreshold(1.1 + 0.01 * (cycle % 7))
        tear.UpdateTimeStep(float(1 + cycle % 2))
        source.SetLatticeSpacing(1e-9 if bad else 0.5 + 0.1 * (cycle % 3))
        source.UpdateTimeStep(0.01)
        tetrahedralize.SetRadiusEdgeRatio(0.5 if bad else 1.4 + 0.1 * (cycle % 3))
        tetrahedralize.Update()
        assert (tear.GetOutput().GetNumberOfPoints() == 0) == bad, cycle
        assert (source.GetOutput().GetNumberOfPoints() == 0) == bad, cycle
        if cycle >= 50 and cycle % 10 == 0:
            samples.append(resident_mib())
    assert len(errors.messages) >= 3 * (CYCLES // 5)
    growth = samples[-1] - samples[0]
    print("resident memory from cycle 50 to %d: %.1f -> %.1f MiB" % (CYCLES, samples[0], samples[-1]))
    # a leak of even 20 KiB per cycle would show as 9 MiB here
    assert growth < 4.0, samples
    slope = numpy.polyfit(numpy.arange(len(samples)), samples, 1)[0]
    assert slope < 0.05, samples  # MiB per 10 cycles
