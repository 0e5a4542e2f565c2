# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: the beam follows the built-in mass-interaction model pulling it apart.

    pvpython Examples/ParaView/pull_apart.py [--plugin PATH] [--out DIR]

Loads MGMPlugin, builds MGM Mass Interaction -> MGM Flood -> MGM Filter -> MGM Motion Map
with the proxies' pvpython names, and saves the last frame as a .vtu. In the GUI the same
filters are under Filters > MGM.
"""
import argparse
import os

from paraview.simple import (LoadPlugin, SaveData, UpdatePipeline, XMLUnstructuredGridReader)

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", default=os.environ.get(
    "MGM_PLUGIN", os.path.join(SOURCE_DIR, "build", "lib", "paraview-plugins", "MGMPlugin", "MGMPlugin.so")))
parser.add_argument("--out", default="out")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
beam = XMLUnstructuredGridReader(FileName=[os.path.join(SOURCE_DIR, "Data", "beam.vtu")])
model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=0.5)  # noqa: F821
flood = MGMFlood(Input=beam, Particles=model, Metric="Topological", MaximumNumberOfParticles=8)  # noqa: F821
selection = MGMFilter(Input=flood, Particles=model, Mode="Count", Count=4)  # noqa: F821
motion = MGMMotionMap(Input=selection, Particles=model, Method="Shape Matching",  # noqa: F821
                      ShapeMatchingMode="Linear", Beta=0.3)
last = model.TimestepValues[-1]
UpdatePipeline(time=last, proxy=motion)
os.makedirs(args.out, exist_ok=True)
path = os.path.join(args.out, "beam-pulled.vtu")
SaveData(path, proxy=motion)
bounds = motion.GetDataInformation().GetBounds()
print("pulled the beam to x in [%.2f, %.2f] at t = %.2f s; wrote %s" % (bounds[0], bounds[1], last, path))
