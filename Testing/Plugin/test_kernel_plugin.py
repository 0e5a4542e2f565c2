# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: a kernel from another plugin (Testing/Plugin/WendlandKernel) appears in MGM
Motion Map's kernel list and drives the weighted mean and the tear.

The weighted mean of eq. 4-5 with Wendland's function is computed here from the filter's
association and the particles, and compared with the motion map's output.

    MGM_PLUGIN=... MGM_KERNEL_PLUGIN=... MGM_SOURCE_DIR=. pvpython Testing/Plugin/test_kernel_plugin.py
"""
import math
import os

from paraview import servermanager
from paraview.simple import LoadPlugin, UpdatePipeline, XMLUnstructuredGridReader
from pv_testing import SOURCE, check  # noqa: E402



def wendland(r, e):
    q = e * r
    return (1.0 - q) ** 4 * (4.0 * q + 1.0) if q < 1.0 else 0.0


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    LoadPlugin(os.environ["MGM_KERNEL_PLUGIN"], remote=False, ns=globals())
    mesh = XMLUnstructuredGridReader(FileName=[os.path.join(SOURCE, "Data", "beam.vtu")])
    model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=1.0)  # noqa: F821
    flood = MGMFlood(Input=mesh, Particles=model, MaximumNumberOfParticles=6)  # noqa: F821
    selection = MGMFilter(Input=flood, Particles=model, Mode="Count", Count=6)  # noqa: F821
    motion = MGMMotionMap(Input=selection, Particles=model, Method="Weighted Mean")  # noqa: F821
    kernels = motion.GetProperty("Kernel").Available
    check("Wendland" in kernels, "the kernel list %s lacks the other plugin's Wendland" % kernels)
    motion.Kernel = "Wendland"
    motion.Kernel.ShapeParameter = 0.4
    end = model.TimestepValues[-1]
    UpdatePipeline(time=end, proxy=motion)
    moved = servermanager.Fetch(motion)
    UpdatePipeline(time=0.0, proxy=selection)
    rest = servermanager.Fetch(selection)
    # the particles at rest and at the end, from the same source through `import mgm`
    import mgm
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    source = mgm.vtkMGMMassInteractionSource()
    source.SetScenarioToPullApart()
    source.SetLatticeSpacing(1.0)
    source.UpdateTimeStep(0.0)
    start = vtkPolyData()
    start.DeepCopy(source.GetOutput())
    source.UpdateTimeStep(end)
    now = source.GetOutput()
    check(now.GetPoint(0) != start.GetPoint(0), "the particles do not move")
    ids = start.GetPointData().GetArray("ParticleId")
    index = {int(ids.GetTuple1(i)): i for i in range(ids.GetNumberOfTuples())}
    association = rest.GetPointData().GetArray("MGM_ParticleIds")
    worst, checked = 0.0, 0
    for v in range(rest.GetNumberOfPoints()):
        x = rest.GetPoint(v)
        total, shift = 0.0, [0.0, 0.0, 0.0]
        for k in range(association.GetNumberOfComponents()):
            pid = int(association.GetComponent(v, k))
            if pid < 0:
                continue
            p0, p1 = start.GetPoint(index[pid]), now.GetPoint(index[pid])
            phi = wendland(math.dist(x, p0), 0.4)
            total += phi
            shift = [shift[c] + phi * (p1[c] - p0[c]) for c in range(3)]
        if total > 0.0:
            y = moved.GetPoint(v)
            worst = max(worst, max(abs(y[c] - x[c] - shift[c] / total) for c in range(3)))
            checked += 1
    check(checked > 0.9 * rest.GetNumberOfPoints(), "only %d vertices have Wendland weights" % checked)
    check(worst < 1e-12, "the Wendland weighted mean is off by %g" % worst)

    # the tear rebuilds the torn points' motion with the same kernel
    tear = MGMTear(Input=motion, Particles=model, ParticleEvents=0)  # noqa: F821
    UpdatePipeline(time=end, proxy=tear)
    torn = servermanager.Fetch(tear)
    check(torn.GetNumberOfPoints() > moved.GetNumberOfPoints(), "the pulled beam did not tear")
    check(torn.GetCellData().GetArray("MGM_Fragment").GetRange()[1] >= 1, "one fragment only")
    print("test_kernel_plugin: passed (Wendland within %g over %d vertices)" % (worst, checked))


main()
