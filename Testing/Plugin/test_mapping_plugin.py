# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: MGM Mapping, the whole MGM in one proxy. Its preset list is vtkMGMPresets'; with
its defaults on the pull-apart model it tears the beam; a preset and an override give the
same mesh as the four stage proxies set alike (the time rules: Testing/Python/test_mapping.py).

    MGM_PLUGIN=... MGM_SOURCE_DIR=. pvpython Testing/Plugin/test_mapping_plugin.py
"""
import os

from paraview import servermanager
from paraview.simple import LoadPlugin, UpdatePipeline, XMLUnstructuredGridReader
from pv_testing import SOURCE, check  # noqa: E402



def points(data):
    p = data.GetPoints()
    return [p.GetPoint(i) for i in range(p.GetNumberOfPoints())]


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    import mgm
    mesh = XMLUnstructuredGridReader(FileName=[os.path.join(SOURCE, "Data", "beam.vtu")])
    model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=1.0)  # noqa: F821
    mapping = MGMMapping(Input=mesh, Particles=model)  # noqa: F821
    listed = list(mapping.GetProperty("Preset").Available)
    check(listed == ["Custom"] + [p.name for p in mgm.presets()], "the preset list %s is not vtkMGMPresets'" % listed)
    check(mapping.Preset == "ACF07-SOFA", "default preset %s" % mapping.Preset)
    end = model.TimestepValues[-1]
    check(list(mapping.TimestepValues) == list(model.TimestepValues), "the mapping follows the model's time steps")
    UpdatePipeline(time=end, proxy=mapping)
    torn = servermanager.Fetch(mapping)
    fragments = torn.GetCellData().GetArray("MGM_Fragment")
    check(fragments is not None and fragments.GetRange()[1] >= 1, "the defaults tear the pulled beam")

    # a preset and an override, against the four stage proxies set alike
    mapping.Preset = "Fig8-ShapeMatching-Clusters"
    mapping.Method = "Mean"
    UpdatePipeline(time=end, proxy=mapping)
    mapped = servermanager.Fetch(mapping)
    flood = MGMFlood(Input=mesh, Particles=model, Metric="Geometric", MaximumNumberOfParticles=4)  # noqa: F821
    selection = MGMFilter(Input=flood, Particles=model, Mode="Count", Count=4, Unreached="Nearest Particle")  # noqa: F821
    motion = MGMMotionMap(Input=selection, Particles=model, Method="Mean")  # noqa: F821
    tear = MGMTear(Input=motion, Particles=model, ParticleEvents=0, BrokenLinkEvents=0)  # noqa: F821
    UpdatePipeline(time=end, proxy=tear)
    chained = servermanager.Fetch(tear)
    check(mapped.GetNumberOfCells() == chained.GetNumberOfCells(), "cells %d vs %d" % (
        mapped.GetNumberOfCells(), chained.GetNumberOfCells()))
    check(points(mapped) == points(chained), "MGM Mapping and the chain differ")
    print("MGM Mapping: the preset list, the defaults' tear, preset + override = chain: ok")


if __name__ == "__main__":
    main()
