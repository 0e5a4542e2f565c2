# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the array names of the panels are lists of the inputs' arrays, with "(none)":
the influence of MGM Filter, the omega of MGM Motion Map (the particles' point arrays) and
the hybrid flood's arc and node weights (the mesh's arrays); Influence is chosen when the
particles have it, else (none), which runs as "no array".

    MGM_PLUGIN=... MGM_SOURCE_DIR=. pvpython Testing/Plugin/test_array_lists_plugin.py
"""
import os

from paraview.simple import Calculator, LoadPlugin, UpdatePipeline, XMLUnstructuredGridReader
from pv_testing import SOURCE, check  # noqa: E402



def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    mesh = XMLUnstructuredGridReader(FileName=[os.path.join(SOURCE, "Data", "beam.vtu")])
    model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=1.0)  # noqa: F821
    weighted = Calculator(Input=model, ResultArrayName="Influence", Function="1 + 0.01 * coordsX")
    volumes = Calculator(Input=mesh, ResultArrayName="stiffness", Function="1 + coordsY * coordsY")
    for source in (model, weighted, mesh, volumes):
        UpdatePipeline(proxy=source)

    plain = MGMFilter(Input=MGMFlood(Input=mesh, Particles=model), Particles=model)  # noqa: F821
    listed = list(plain.GetProperty("InfluenceArrayName").Available)
    check(listed == ["(none)", "ParticleId"], "influence list %s" % listed)
    check(plain.InfluenceArrayName == "(none)", "without Influence the choice is (none), not %s" % plain.InfluenceArrayName)
    UpdatePipeline(time=0.0, proxy=plain)  # (none) runs: every coefficient 1

    flood = MGMFlood(Input=volumes, Particles=weighted, Metric="Hybrid")  # noqa: F821
    selection = MGMFilter(Input=flood, Particles=weighted)  # noqa: F821
    check(selection.InfluenceArrayName == "Influence", "with Influence the choice is Influence")
    check("stiffness" in list(flood.GetProperty("ArcWeightArrayName").Available), "the mesh's arrays are listed")
    check(flood.ArcWeightArrayName == "(none)" and flood.NodeWeightArrayName == "(none)", "hybrid defaults (none)")
    motion = MGMMotionMap(Input=selection, Particles=weighted, Method="Shape Matching")  # noqa: F821
    listed = list(motion.GetProperty("ShapeMatchingWeightArrayName").Available)
    check(listed == ["(none)", "Influence", "ParticleId"], "omega list %s" % listed)
    flood.ArcWeightArrayName = "stiffness"
    motion.ShapeMatchingWeightArrayName = "Influence"
    UpdatePipeline(time=model.TimestepValues[-1], proxy=motion)
    print("array lists: ok")


if __name__ == "__main__":
    main()
