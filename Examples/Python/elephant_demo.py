#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The MGM demo: a tetrahedral elephant follows 47 particles that bend and twist it, and
a hexahedral beam follows the built-in mass-interaction model pulling it apart, and tears
in two where the model's links break (vtkMGMTear).

    scripts/demo.sh                      # installs, builds, then runs this
    python3 Examples/Python/elephant_demo.py --out out   # with mgm importable

Both use the direct mapping of the paper's Table 1: geometric flood, each vertex keeps
its nearest particle, and moves by that particle's displacement from the rest shape.
Writes to --out: elephant.pvd and beam.pvd (+ .vtu frames), their particles (.pvd +
.vtp frames), and PNG frames rendered headlessly through OSMesa in png/.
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
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402


def build_pipeline(mesh_file, particles, tear=False):
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(mesh_file)

    flood = mgm.vtkMGMFlood()  # 4.1.1: weight of every (vertex, particle) pair
    flood.SetInputConnection(mesh.GetOutputPort())
    flood.SetSourceConnection(particles.GetOutputPort())
    flood.SetMetricToGeometric()
    flood.SetMaximumNumberOfParticles(4)

    selection = mgm.vtkMGMFilter()  # 4.1.2: keep the nearest particle
    selection.SetInputConnection(flood.GetOutputPort())
    selection.SetSourceConnection(particles.GetOutputPort())
    selection.SetModeToNearest()

    motion = mgm.vtkMGMMotionMap()  # 4.2: direct mapping
    motion.SetInputConnection(selection.GetOutputPort())
    motion.SetSourceConnection(particles.GetOutputPort())
    motion.SetMethodToMean()
    motion.SetReferenceToInitial()
    if not tear:
        return mesh, motion, None  # keep the reader alive: a port does not
    torn = mgm.vtkMGMTear()  # 4.3: the mesh tears where the model's links break
    torn.SetInputConnection(motion.GetOutputPort())
    torn.SetSourceConnection(particles.GetOutputPort())
    torn.SetParticleEvents(False)
    torn.SetBrokenLinkEvents(True)
    return mesh, torn, motion


def render_python():
    python = os.environ.get("MGM_RENDER_PYTHON", os.path.expanduser("~/.cache/mgm/render-venv/bin/python"))
    if not os.path.exists(python):
        sys.exit("the render venv is missing (%s): run scripts/setup.sh, or pass --no-render" % python)
    return python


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
    scenes.append(("elephant", args.mesh, motion_csv, False, ["--up", "y"]))
    pull = mgm.vtkMGMMassInteractionSource()  # the beam: the built-in model, pulled apart
    pull.SetScenarioToPullApart()
    pull.SetLatticeSpacing(0.5)
    scenes.append(("beam", os.path.join(SOURCE_DIR, "Data", "beam.vtu"), pull, True,
                   ["--view", "front", "--elevation", "15"]))
    renderer = os.path.join(SOURCE_DIR, "Testing", "Render", "mgm_render.py")
    for name, mesh_file, particles, tear, view in scenes:
        start = time.perf_counter()
        _, motion, _ = build_pipeline(mesh_file, particles, tear)
        times = mgm.time_steps(motion)
        if args.frames:
            times = times[: args.frames]
        meshes = mgm.write_time_series(motion, os.path.join(args.out, name + ".pvd"), times)
        points = mgm.write_time_series(particles, os.path.join(args.out, name + "-particles.pvd"), times)
        grid = motion.GetOutput()
        print("%s: mapped %d frames of %d particles onto %d vertices / %d cells in %.2f s" % (
            name, len(times), particles.GetOutput().GetNumberOfPoints(), grid.GetNumberOfPoints(),
            grid.GetNumberOfCells(), time.perf_counter() - start))
        if tear:
            events = grid.GetFieldData().GetArray("MGM_TearEvents")
            print("  torn: %d events, %d fragments at the end" % (
                events.GetNumberOfTuples(), grid.GetCellData().GetArray("MGM_Fragment").GetRange()[1] + 1))
        print("  wrote %s and %s (%d frames each)" % (meshes[-1], points[-1], len(meshes) - 1))
        if args.no_render:
            continue
        command = [render_python(), renderer, "render", meshes[-1], "--all-frames", "--outdir",
                   os.path.join(args.out, "png"), "--prefix", name, "--array", "MGM_Displacement",
                   "--particles", points[-1], "--size", "640", "480"] + view
        subprocess.run(command, check=True)
    if args.no_render:
        return
    print("open out/*.pvd in ParaView, or look at %s" % os.path.join(args.out, "png"))


if __name__ == "__main__":
    main()
