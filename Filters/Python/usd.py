# SPDX-License-Identifier: GPL-3.0-or-later
"""The animation handed to Blender, Houdini or Maya: a USD stage with time samples.

    import mgm
    mgm.write_usd(skin, "out/beam-skin.usdc")          # any MGM output, every time step

or, from a series already written (the demo's out/beam-skin.pvd):

    python3 -m mgm.usd out/beam-skin.pvd out/beam-skin.usdc

In Blender: File > Import > Universal Scene Description (.usd*), then play. The stage holds
one mesh, time-sampled: its points every frame; its faces, UVs (primvars:st) and normals
when they change (a tear); the skin's caps, or a torn mesh's crack faces, as the
GeomSubset "crack" with its own material (the rest: "skin"). A mesh's frames (MGM Tear,
Motion Map, Mapping) are taken by their fragments' outer surfaces.

The stage is written by mgm_usd.py in the render venv (Pixar's `usd-core`, pinned in
Testing/Render/requirements.txt, beside the `vtk` wheel; scripts/setup.sh makes it,
MGM_RENDER_PYTHON names another), never in this process: the frames are written as files
first.
"""
import argparse
import os
import subprocess
import sys
import tempfile

from .series import write_time_series
from .sheets import render_python

WRITER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mgm_usd.py")


def convert(series, path, fps=24.0, up_axis="Y", name=None):
    """Write the .pvd series `series` (or one .vtp/.vtu file) as the USD stage `path`
    (.usdc, .usda or .usd). Raises RuntimeError with the writer's message when it fails."""
    command = [render_python(), WRITER, series, "-o", path, "--fps", repr(float(fps)), "--up-axis", up_axis]
    if name:
        command += ["--name", name]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError("the USD stage was not written: " + (result.stderr.strip()[-2000:] or result.stdout))
    return path


def write_usd(algorithm, path, times=None, port=0, fps=24.0, up_axis="Y", name=None):
    """Update `algorithm` at each time (default: all its TIME_STEPS) and write its output
    port `port` as the USD stage `path`: frame k + 1 of the stage is times[k]. Returns path."""
    with tempfile.TemporaryDirectory(prefix="mgm-usd-") as frames:
        series = write_time_series(algorithm, os.path.join(frames, "frames.pvd"), times, port)[-1]
        stem = os.path.splitext(os.path.basename(path))[0]
        return convert(series, path, fps, up_axis, name or stem)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m mgm.usd", description=__doc__.split("\n\n")[0])
    parser.add_argument("series", help="a .pvd series written by MGM (mgm.write_time_series, the demo)")
    parser.add_argument("output", help="the stage: .usdc (binary), .usda (text) or .usd")
    parser.add_argument("--fps", type=float, default=24.0, help="frames per second (default 24)")
    parser.add_argument("--up-axis", choices=["Y", "Z"], default="Y", help="the stage's up axis (default Y)")
    args = parser.parse_args(argv)
    try:
        convert(args.series, args.output, args.fps, args.up_axis)
    except RuntimeError as error:
        print("mgm.usd: %s" % error, file=sys.stderr)
        return 1
    print("mgm.usd: wrote %s (in Blender: File > Import > Universal Scene Description)" % args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
