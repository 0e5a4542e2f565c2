#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The MGM demo: a tetrahedral elephant follows 47 particles that bend and twist it, and
a hexahedral beam follows the built-in mass-interaction model pulling it apart, and tears
in two where the model's links break (vtkMGMTear).

    scripts/demo.sh                      # installs, builds, then runs this
    python3 Examples/Python/elephant_demo.py --out out   # with mgm importable

The elephant uses a smooth mapping (geometric flood, the 4 nearest particles, their
kernel-weighted mean, eq. 4-5); the beam the direct mapping of the paper's Table 1 (each
vertex keeps its nearest particle), so that its torn pieces follow their particles.
Writes to --out: elephant.pvd and beam.pvd (+ .vtu frames), their particles (.pvd +
.vtp frames), the beam's own surface carried and torn with it by MGM Skin (beam-skin.pvd
+ .vtp frames, its crack capped; beam-skin.usdc, the same as a USD stage for Blender), PNG frames rendered headlessly through OSMesa in png/
(1280 x 720, titled, timed, with a colour bar) and movies of each (elephant.mp4 / .gif,
beam.mp4 / .gif, beam-skin.mp4 / .gif).
"""
import argparse
import os
import subprocess
import sys
import time

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD_DIR = os.environ.get("MGM_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))
sys.path.insert(0, os.path.join(BUILD_DIR, "lib", "python%d.%d" % sys.version_info[:2], "site-packages"))

import mgm  # noqa: E402
import mgm.sheets  # noqa: E402
import mgm.usd  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402


def beam_skin(mesh, torn):
    """The beam's own surface, finer than its hexahedra and with texture coordinates (the
    asset an animator would bring), carried and torn with the mesh by MGM Skin."""
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
    from vtkmodules.vtkFiltersTexture import vtkTextureMapToCylinder
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(mesh.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(surface.GetOutputPort())
    finer = vtkLinearSubdivisionFilter()
    finer.SetInputConnection(triangles.GetOutputPort())
    finer.SetNumberOfSubdivisions(2)
    textured = vtkTextureMapToCylinder()
    textured.SetInputConnection(finer.GetOutputPort())
    skin = mgm.vtkMGMSkin()
    skin.SetInputConnection(0, torn.GetOutputPort())
    skin.SetSurfaceConnection(textured.GetOutputPort())
    skin.keep = (surface, triangles, finer, textured)  # (a port does not keep its algorithm alive)
    return skin


def build_pipeline(mesh_file, particles, tear=False):
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(mesh_file)

    flood = mgm.vtkMGMFlood()  # 4.1.1: weight of every (vertex, particle) pair
    flood.SetInputConnection(mesh.GetOutputPort())
    flood.SetSourceConnection(particles.GetOutputPort())
    flood.SetMetricToGeometric()
    flood.SetMaximumNumberOfParticles(4)

    selection = mgm.vtkMGMFilter()  # 4.1.2: the nearest particle (torn beam) or the 4 nearest
    selection.SetInputConnection(flood.GetOutputPort())
    selection.SetSourceConnection(particles.GetOutputPort())
    motion = mgm.vtkMGMMotionMap()  # 4.2
    motion.SetInputConnection(selection.GetOutputPort())
    motion.SetSourceConnection(particles.GetOutputPort())
    motion.SetReferenceToInitial()
    if tear:  # the direct mapping of Table 1: pieces that follow their particle
        selection.SetModeToNearest()
        motion.SetMethodToMean()
    else:  # a smooth mapping: the weighted mean of the 4 nearest (eq. 4-5)
        selection.SetModeToCount()
        selection.SetCount(4)
        motion.SetMethodToWeightedMean()
        kernel = mgm.vtkMGMGaussianKernel()
        kernel.SetShapeParameter(1.0 / mgm.particle_spacing(particles))  # one spacing wide
        motion.SetKernel(kernel)
    if not tear:
        return mesh, motion, None  # keep the reader alive: a port does not
    torn = mgm.vtkMGMTear()  # 4.3: the mesh tears where the model's links break
    torn.SetInputConnection(motion.GetOutputPort())
    torn.SetSourceConnection(particles.GetOutputPort())
    torn.SetParticleEvents(False)
    torn.SetBrokenLinkEvents(True)
    return mesh, torn, motion


def render_python():
    try:
        return mgm.sheets.render_python()
    except RuntimeError as missing:
        sys.exit("%s; or pass --no-render" % missing)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default=os.path.join(BUILD_DIR, "Data", "elephant.vtu"))
    parser.add_argument("--motion", default=os.path.join(SOURCE_DIR, "Data", "elephant-motion.csv"))
    parser.add_argument("--out", default="out")
    parser.add_argument("--frames", type=int, default=0, help="only the first N frames (0: all)")
    parser.add_argument("--no-render", action="store_true", help="write the series only")
    args = parser.parse_args()
    for path in (args.mesh, args.motion):
        if not os.path.exists(path):
            sys.exit("missing input %s: build the project first (scripts/demo.sh does)" % path)

    scenes = []
    motion_csv = mgm.vtkMGMParticleReader()  # the elephant: a motion from a CSV file
    motion_csv.SetFileName(args.motion)
    # (close enough to fill the frame, translucent enough that its particles show)
    scenes.append(("elephant", args.mesh, motion_csv, False, ["--up", "y", "--view", "side", "--azimuth", "20",
                                                              "--zoom", "0.85", "--opacity", "0.55"]))
    pull = mgm.vtkMGMMassInteractionSource()  # the beam: the built-in model, pulled apart
    pull.SetScenarioToPullApart()
    pull.SetLatticeSpacing(0.5)
    scenes.append(("beam", os.path.join(SOURCE_DIR, "Data", "beam.vtu"), pull, True,
                   ["--view", "front", "--elevation", "20", "--azimuth", "15", "--opacity", "0.85"]))
    renderer = os.path.join(SOURCE_DIR, "Testing", "Render", "mgm_render.py")
    for name, mesh_file, particles, tear, view in scenes:
        start = time.perf_counter()
        pipeline = build_pipeline(mesh_file, particles, tear)
        motion = pipeline[1]
        times = mgm.time_steps(motion)
        if args.frames:
            times = times[: args.frames]
        meshes = mgm.write_time_series(motion, os.path.join(args.out, name + ".pvd"), times)
        points = mgm.write_time_series(particles, os.path.join(args.out, name + "-particles.pvd"), times)
        grid = motion.GetOutput()
        print("%s: mapped %d frames of %d particles onto %d vertices / %d cells in %.2f s" % (
            name, len(times), particles.GetOutput().GetNumberOfPoints(), grid.GetNumberOfPoints(),
            grid.GetNumberOfCells(), time.perf_counter() - start))
        renders = [(meshes[-1], name, ["--array", "MGM_Fragment", "--categorical"] if tear else
                    ["--array", "MGM_Displacement"])]
        if tear:
            events = grid.GetFieldData().GetArray("MGM_TearEvents")
            print("  torn: %d events, %d fragments at the end" % (
                events.GetNumberOfTuples(), grid.GetCellData().GetArray("MGM_Fragment").GetRange()[1] + 1))
            skin = beam_skin(pipeline[0], motion)
            skins = mgm.write_time_series(skin, os.path.join(args.out, name + "-skin.pvd"), times)
            print("  its own surface (MGM Skin): %d polygons at the end, its crack capped; wrote %s" % (
                skin.GetOutput().GetNumberOfPolys(), skins[-1]))
            renders.append((skins[-1], name + "-skin", ["--array", "MGM_SkinMaterial", "--categorical"]))
            if not args.no_render:  # (the stage is written in the render venv, with usd-core)
                stage = mgm.usd.convert(skins[-1], os.path.join(args.out, name + "-skin.usdc"))
                print("  for Blender (File > Import > Universal Scene Description): wrote %s" % stage)
        print("  wrote %s and %s (%d frames each)" % (meshes[-1], points[-1], len(meshes) - 1))
        if args.no_render:
            continue
        titles = {"elephant": "MGM: the elephant follows 47 particles (weighted mean of the 4 nearest)",
                  "beam": "MGM: the beam follows the mass-interaction model and tears where its links break",
                  "beam-skin": "MGM Skin: the beam's own surface tears with it, its crack capped (orange)"}
        for series, label, colours in renders:
            skinned = label.endswith("-skin")  # (opaque, turned to show the crack's cap)
            command = [render_python(), renderer, "render", series, "--all-frames", "--outdir",
                       os.path.join(args.out, "png"), "--prefix", label] + colours + [
                       "--size", "1280", "720", "--title", titles[label], "--show-time", "--fxaa", "--fit", "all",
                       "--movie", os.path.join(args.out, label + ".mp4"), os.path.join(args.out, label + ".gif")] + (
                       ["--view", "front", "--elevation", "20", "--azimuth", "50"] if skinned else
                       ["--particles", points[-1], "--colorbar"] + view)
            subprocess.run(command, check=True)
    if args.no_render:
        return
    print("open out/*.pvd in ParaView, or look at %s" % os.path.join(args.out, "png"))


if __name__ == "__main__":
    main()
