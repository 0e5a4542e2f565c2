# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the demo as a ParaView state file (default out/demo.pvsm): the hexahedral beam
pulled apart by the built-in model (MGM Mass Interaction, Pull Apart) through MGM Mapping
with its default preset (ACF07-SOFA: SOFA's barycentric mapping, tearing), coloured by
fragment, beside the model's particles, the time in a corner.

    cd <repository>
    PV_PLUGIN_PATH=build/lib/paraview-plugins/MGMPlugin xvfb-run -a pvpython Examples/ParaView/make_demo_state.py [out/demo.pvsm]

(scripts/demo.sh runs it.) Open it from the repository's root, the plugin loaded at
start-up, and press play:

    PV_PLUGIN_PATH=build/lib/paraview-plugins/MGMPlugin paraview --state=out/demo.pvsm

The mesh's path in it, Data/beam.vtu, is relative to the directory ParaView starts in.
"""
import os
import sys

from paraview.simple import (AnnotateTimeFilter, ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction, GetScalarBar,
                             GetDisplayProperties, MGMMapping, MGMMassInteraction, RenameSource, SaveState, Show,
                             XMLUnstructuredGridReader)

OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "demo.pvsm")
mesh = XMLUnstructuredGridReader(FileName=["Data/beam.vtu"])
RenameSource("beam.vtu", mesh)
model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=1.0)
RenameSource("the beam pulled apart", model)
mapping = MGMMapping(Input=mesh, Particles=model)
RenameSource("MGM Mapping (ACF07-SOFA)", mapping)
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1280, 720]
view.OrientationAxesVisibility = 1
shown = Show(mapping, view)
ColorBy(shown, ("CELLS", "MGM_Fragment"))
fragments = GetColorTransferFunction("MGM_Fragment")
fragments.ApplyPreset("Rainbow Uniform", True)
shown.SetScalarBarVisibility(view, True)
particles = Show(model, view)
particles.SetRepresentationType("Points")
particles.PointSize = 6
particles.RenderPointsAsSpheres = 1
particles.AmbientColor = particles.DiffuseColor = [1.0, 0.82, 0.15]
clock = AnnotateTimeFilter(Input=model, Format="t = {time:.2f} s")
RenameSource("time", clock)
label = Show(clock, view)
label.WindowLocation = "Upper Left Corner"
label.FontSize = 24
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
# the colours of the fragments there are at the end, one each; the state opens at the start
scene.AnimationTime = model.TimestepValues[-1]
pieces = int(mapping.CellData["MGM_Fragment"].GetRange()[1]) + 1
fragments.RescaleTransferFunction(0.0, max(1.0, pieces - 1.0))
fragments.Discretize = 1
fragments.NumberOfTableValues = max(2, pieces)
fragments.AutomaticRescaleRangeMode = "Never"
bar = GetScalarBar(fragments, view)
bar.Title = "fragment"
bar.AutomaticLabelFormat = 0
bar.LabelFormat = bar.RangeLabelFormat = "%.0f"
scene.AnimationTime = model.TimestepValues[0]
view.CameraPosition = [5.0, -26.0, 14.0]
view.CameraFocalPoint = [5.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.35, 0.94]
os.makedirs(os.path.dirname(os.path.abspath(OUT)), exist_ok=True)
SaveState(OUT)
print("wrote", OUT)
