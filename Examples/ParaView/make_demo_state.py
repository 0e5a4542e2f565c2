# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the demo as a ParaView state file (default Examples/ParaView/demo.pvsm, the one
that ships), two views side by side:

- the tetrahedral elephant following the 47 particles of Data/elephant-motion.csv, as the
  explicit chain of the four stages (MGM Flood, MGM Filter, MGM Motion Map: a smooth
  mapping, the Gaussian-weighted mean of the 4 nearest particles, eq. 4-5), coloured by
  the displacement;
- the hexahedral beam pulled apart by the built-in model (MGM Mass Interaction, Pull
  Apart) through MGM Mapping with its default preset (ACF07-SOFA: SOFA's barycentric
  mapping, tearing), coloured by fragment;

each beside its particles, with a colour bar and the time in a corner.

    cd <repository>
    PV_PLUGIN_PATH=build/lib/paraview-plugins/MGMPlugin Testing/Plugin/with_xvfb.sh pvpython Examples/ParaView/make_demo_state.py [out.pvsm]

Open it from the repository's root after the quick start (the elephant's mesh,
build/Data/elephant.vtu, is made by the build), the plugin loaded at start-up, and press
play:

    PV_PLUGIN_PATH=build/lib/paraview-plugins/MGMPlugin paraview --state=Examples/ParaView/demo.pvsm

Its data paths (build/Data/elephant.vtu, Data/elephant-motion.csv, Data/beam.vtu) are
relative to the directory ParaView starts in.
"""
import os
import sys

from paraview.simple import (AnnotateTimeFilter, AssignViewToLayout, ColorBy, CreateLayout, CreateView, ExtractSurface,
                             GetAnimationScene,
                             GetColorTransferFunction, GetScalarBar, MGMFilter, MGMFlood, MGMMapping, MGMMassInteraction,
                             MGMMotionMap, MGMParticleReader, OutputPort, RenameSource, SaveState, SetActiveView,
                             Show, Text,
                             XMLUnstructuredGridReader)

OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "demo.pvsm")
LIME = [0.55, 1.0, 0.2]  # the particles: a colour in neither colour map
PIECE_COLOURS = [[0.12, 0.47, 0.71], [0.84, 0.15, 0.16], [1.0, 0.5, 0.05], [0.58, 0.4, 0.74], [0.55, 0.34, 0.29],
                 [0.89, 0.47, 0.76], [0.09, 0.75, 0.81], [0.5, 0.5, 0.5]]  # the fragments: distinct, lime-free


def new_view(layout, cell, camera):
    view = CreateView("RenderView")
    AssignViewToLayout(view=view, layout=layout, hint=cell)
    view.OrientationAxesVisibility = 1
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = camera
    SetActiveView(view)
    return view


def show_particles(particles, view):
    shown = Show(particles, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = 6
    shown.RenderPointsAsSpheres = 1
    shown.AmbientColor = shown.DiffuseColor = LIME
    shown.ColorArrayName = ["POINTS", ""]


def show_time(source, view, name):
    clock = AnnotateTimeFilter(Input=source, Format="t = {time:.2f} s")
    RenameSource(name, clock)
    label = Show(clock, view)
    label.WindowLocation = "Upper Right Corner"
    label.FontSize = 11


def show_title(text, view, name):
    title = Text(Text=text)
    RenameSource(name, title)
    label = Show(title, view)
    label.WindowLocation = "Upper Left Corner"
    label.FontSize = 9


def colour_bar(shown, view, array, association, title):
    ColorBy(shown, (association, array) if array != "MGM_Displacement" else (association, array, "Magnitude"))
    shown.SetScalarBarVisibility(view, True)
    table = GetColorTransferFunction(array)
    bar = GetScalarBar(table, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = bar.RangeLabelFormat = "%.2f"
    bar.WindowLocation = "Any Location"  # (inside the view, clear of its edges)
    bar.Orientation = "Vertical"
    bar.Position = [0.8, 0.06]
    bar.ScalarBarLength = 0.3
    bar.TitleFontSize = bar.LabelFontSize = 9
    return table, bar


layout = CreateLayout("MGM demo")
layout.SplitHorizontal(0, 0.5)
layout.SetSize(1280, 720)

# the elephant: the four stages' explicit chain, a smooth mapping
elephant = XMLUnstructuredGridReader(FileName=["build/Data/elephant.vtu"])
RenameSource("elephant.vtu", elephant)
markers = MGMParticleReader(FileName="Data/elephant-motion.csv")
RenameSource("elephant-motion.csv", markers)
flood = MGMFlood(Input=elephant, Particles=markers, Metric="Geometric", MaximumNumberOfParticles=4)
selection = MGMFilter(Input=flood, Particles=markers, Mode="Count", Count=4)
motion = MGMMotionMap(Input=selection, Particles=markers, Method="Weighted Mean", Kernel="Gaussian")
motion.Kernel.ShapeParameter = 10.0  # 1 / the particles' spacing (0.1): one spacing wide
RenameSource("MGM Motion Map (weighted mean)", motion)
left = new_view(layout, 1, ([1.5, 0.5, 2.1], [0.0, 0.08, 0.0], [0.0, 1.0, 0.0]))  # every frame in view
shown = Show(motion, left)
displacement, _ = colour_bar(shown, left, "MGM_Displacement", "POINTS", "displacement")
displacement.ApplyPreset("Viridis (matplotlib)", True)
displacement.RescaleTransferFunction(0.0, 0.45)  # the largest of the run
displacement.AutomaticRescaleRangeMode = "Never"
show_particles(markers, left)
show_time(markers, left, "time (elephant)")
show_title("The elephant: MGM Flood, Filter, Motion Map\n(weighted mean of the 4 nearest particles)", left,
           "title (elephant)")

# the beam: MGM Mapping, one filter with a preset, torn where the model's links break
beam = XMLUnstructuredGridReader(FileName=["Data/beam.vtu"])
RenameSource("beam.vtu", beam)
model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=1.0)
RenameSource("the beam pulled apart", model)
surface = ExtractSurface(Input=beam)  # the asset a user would bring: here the beam's own surface
RenameSource("beam surface (the skin's asset)", surface)
mapping = MGMMapping(Input=beam, Particles=model, Surface=surface)  # output 1: the skin, torn and capped
RenameSource("MGM Mapping (ACF07-SOFA)", mapping)
right = new_view(layout, 2, ([20.0, -21.0, 12.0], [5.0, 0.0, 0.0], [0.0, 0.35, 0.94]))  # (the cap in view)
# shown: the skin (output 1), a surface that keeps its polygons from frame to frame until a
# tear changes them, so ParaView extracts no surface of the volume per frame; the torn mesh
# itself (output 0, by fragment) is a click on the eye away
shown = Show(mapping, right)
fragments, _ = colour_bar(shown, right, "MGM_Fragment", "CELLS", "fragment")
shown.SetScalarBarVisibility(right, False)
shown.Visibility = 0
skin = Show(OutputPort(mapping, 1), right)
materials, _ = colour_bar(skin, right, "MGM_SkinMaterial", "CELLS", "surface")
materials.InterpretValuesAsCategories = 1
materials.AnnotationsInitialized = 1
materials.Annotations = ["0", "skin", "1", "crack"]
materials.IndexedColors = PIECE_COLOURS[0] + PIECE_COLOURS[2]
show_particles(model, right)
show_time(model, right, "time (beam)")
show_title("The beam: MGM Mapping (ACF07-SOFA), its own surface\ntorn where the model's links break, the crack capped",
           right, "title (beam)")

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
# one colour per fragment there is at the end, as categories; the state opens at the start
scene.AnimationTime = model.TimestepValues[-1]
pieces = int(mapping.CellData["MGM_Fragment"].GetRange()[1]) + 1
fragments.InterpretValuesAsCategories = 1
fragments.AnnotationsInitialized = 1
fragments.Annotations = [str(value) for piece in range(pieces) for value in (piece, piece)]
fragments.IndexedColors = [c for piece in range(pieces) for c in PIECE_COLOURS[piece % len(PIECE_COLOURS)]]
scene.AnimationTime = model.TimestepValues[0]
os.makedirs(os.path.dirname(os.path.abspath(OUT)), exist_ok=True)
SaveState(OUT)
print("wrote", OUT)
