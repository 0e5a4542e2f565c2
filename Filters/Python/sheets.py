# SPDX-License-Identifier: GPL-3.0-or-later
"""One motion, many animations, side by side: a contact sheet.

The paper's promise (section 5, Figure 7) is that one meshless motion gives many
animations by changing the mapping's parameters only. contact_sheet runs the four stages
once per setting on the same mesh and motion and renders the results as one labelled
image: a panel per setting under one camera, a title per panel, a shared colour bar; or,
with a movie name, every frame as a movie.

    import mgm
    mgm.contact_sheet("Data/beam.vtu", "Data/beam-motion.csv", ["MHHR07", "ACF07-SOFA"],
                      "sheet.png")

From the command line (or pvpython):

    python3 -m mgm.sheets Data/beam.vtu Data/beam-motion.csv MHHR07 ACF07-SOFA -o sheet.png

Rendering runs in the render venv (the `vtk` wheel through OSMesa; scripts/setup.sh makes
it, MGM_RENDER_PYTHON names another), never in this process: the panels are written as
files first.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

from . import MGMFilters
from .presets import apply_preset, presets
from .series import time_steps, write_time_series

RENDERER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mgm_render.py")
# the arrays of ids, shown one colour per value (a categorical palette)
CATEGORIES = ("MGM_Fragment", "MGM_Cluster", "MGM_SkinMaterial", "MGM_SkinBinding")


def render_python():
    """The render venv's interpreter (MGM_RENDER_PYTHON, else scripts/setup.sh's venv)."""
    python = os.environ.get("MGM_RENDER_PYTHON", os.path.expanduser("~/.cache/mgm/render-venv/bin/python"))
    if not os.path.exists(python):
        raise RuntimeError("no render interpreter at %s: run scripts/setup.sh (it makes the render venv) "
                           "or set MGM_RENDER_PYTHON" % python)
    return python


def _source(item, reader):
    """An algorithm from an algorithm or a file name (read by `reader`)."""
    if isinstance(item, (str, os.PathLike)):
        if not os.path.isfile(item):
            raise FileNotFoundError("no such file: %s" % item)
        algorithm = reader()
        algorithm.SetFileName(str(item))
        return algorithm
    return item


def _chain(mesh, particles, configure):
    """flood -> filter -> motion map -> tear on the same inputs, set by a preset name or a
    function(flood, filter, motion, tear); returns the tear (its output is the panel)."""
    stages = [MGMFilters.vtkMGMFlood(), MGMFilters.vtkMGMFilter(), MGMFilters.vtkMGMMotionMap(),
              MGMFilters.vtkMGMTear()]
    stages[0].SetInputConnection(mesh.GetOutputPort())
    for previous, stage in zip(stages, stages[1:]):
        stage.SetInputConnection(previous.GetOutputPort())
    for stage in stages:
        stage.SetSourceConnection(particles.GetOutputPort())
    if isinstance(configure, str):
        apply_preset(configure, *stages)
    else:
        configure(*stages)
    stages[-1].stages = stages  # the ports do not keep their algorithms alive
    return stages[-1]


def _write(data, stem):
    writer = vtkXMLPolyDataWriter() if data.IsA("vtkPolyData") else vtkXMLUnstructuredGridWriter()
    path = "%s.%s" % (stem, writer.GetDefaultFileExtension())
    writer.SetFileName(path)
    writer.SetInputData(data)
    if not writer.Write():
        raise RuntimeError("could not write " + path)
    return path


def _panel(mesh, particles, setting, time, movie, stem):
    """Write one panel's data (a frame, or the series with movie) and return (label, path).
    A setting is a preset name; (label, function(flood, filter, motion, tear)); or
    (label, algorithm or data set) shown as it is (e.g. the particles, the rest mesh)."""
    label, what = (setting, setting) if isinstance(setting, str) else setting
    if hasattr(what, "IsA") and what.IsA("vtkDataSet"):  # the same in every frame
        return label, _write(what, stem)
    algorithm = what if hasattr(what, "IsA") and what.IsA("vtkAlgorithm") else _chain(mesh, particles, what)
    if movie and time_steps(algorithm):
        return label, write_time_series(algorithm, stem + ".pvd")[-1]
    if not algorithm.UpdateTimeStep(time):  # a source without time steps ignores the time
        raise RuntimeError("the setting %s failed at t = %g (its message is above)" % (label, time))
    return label, _write(algorithm.GetOutputDataObject(0), stem)


def contact_sheet(mesh, particles, settings, output, time=None, movie=False, title=None, columns=None,
                  array="MGM_Displacement", size=(480, 360), render_options=(), workdir=None):
    """Render one motion under several settings as one labelled image (or movie).

    mesh: a vtkUnstructuredGrid algorithm or a .vtu file; particles: a temporal particle
    algorithm or a motion file (.csv, .pvd, .vtp: vtkMGMParticleReader); settings: preset
    names (mgm.presets()), (label, function(flood, filter, motion, tear)) pairs, or (label,
    algorithm or data set) pairs shown as they are (the particles, the rest mesh); output:
    the .png (or, with movie=True, the .mp4 / .gif). time: the frame shown (default the
    last); columns: panels per row (default: as square as it gets); render_options: more
    options of the renderer (e.g. ["--view", "side", "--up", "y"]). Returns the output path.
    """
    settings = list(settings)
    if not settings:
        raise ValueError("no settings: give preset names (%s) or (label, function) pairs"
                         % ", ".join(p.name for p in presets()))
    mesh = _source(mesh, vtkXMLUnstructuredGridReader)
    particles = _source(particles, MGMFilters.vtkMGMParticleReader)
    steps = time_steps(particles)
    if time is None:
        time = steps[-1] if steps else 0.0
    own = workdir is None
    workdir = tempfile.mkdtemp(prefix="mgm-sheet-") if own else str(workdir)
    panels = [_panel(mesh, particles, setting, time, movie, os.path.join(workdir, "panel_%02d" % k))
              for k, setting in enumerate(settings)]
    labels, files = [label for label, _ in panels], [path for _, path in panels]
    columns = columns or next(c for c in range(1, len(files) + 1) if c * c >= len(files))
    rows = -(-len(files) // columns)
    command = [render_python(), RENDERER, "render"] + files + [
        "--grid", "%dx%d" % (columns, rows), "--labels"] + labels + [
        "--array", array, "--colorbar", "--fxaa", "--fit", "all", "--size", str(size[0]), str(size[1])]
    if array in CATEGORIES:
        command += ["--categorical"]  # (fragments of close ids in colours apart)
    if title:
        command += ["--title", title]
    if movie:
        command += ["--all-frames", "--outdir", os.path.join(workdir, "frames"), "--movie", str(output), "--show-time"]
    else:
        command += ["--frame", "0", "-o", str(output), "--show-time", "--time", repr(float(time))]
    command += list(render_options)
    result = subprocess.run(command, capture_output=True, text=True)
    if own:
        shutil.rmtree(workdir, ignore_errors=True)
    if result.returncode != 0:
        raise RuntimeError("the renderer failed: %s%s" % (result.stdout, result.stderr))
    return str(output)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m mgm.sheets", description=__doc__.splitlines()[0])
    parser.add_argument("mesh", help="the volumetric mesh (.vtu)")
    parser.add_argument("motion", help="the particles' motion (.csv, .pvd, .vtp)")
    parser.add_argument("presets", nargs="+", help="preset names, one panel each (--list shows them)")
    parser.add_argument("-o", "--output", default="sheet.png", help="the image, or the movie with --movie")
    parser.add_argument("--time", type=float, help="the frame shown (default: the last)")
    parser.add_argument("--movie", action="store_true", help="every frame, as a movie (.mp4 or .gif)")
    parser.add_argument("--title")
    parser.add_argument("--columns", type=int)
    parser.add_argument("--array", default="MGM_Displacement", help="the array that colours the panels")
    parser.add_argument("--size", type=int, nargs=2, default=(480, 360), help="of one panel")
    parser.add_argument("--view", default="iso")
    parser.add_argument("--up", default="z")
    if argv is None:
        argv = sys.argv[1:]
    if "--list" in argv:
        for p in presets():
            print("%-28s %s" % (p.name, p.classification))
        return 0
    args = parser.parse_args(argv)
    try:
        out = contact_sheet(args.mesh, args.motion, args.presets, args.output, time=args.time, movie=args.movie,
                            title=args.title, columns=args.columns, array=args.array, size=args.size,
                            render_options=["--view", args.view, "--up", args.up])
    except (ValueError, RuntimeError, FileNotFoundError) as error:
        print("mgm.sheets: %s" % error, file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
