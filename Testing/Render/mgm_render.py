#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Headless renderer and image comparison for MGM results (OSMesa, no X, no GPU).

Render a .vtu/.vtp file, or frames of a .pvd series, to PNG; compare a PNG with a
baseline. It runs in the render venv (the `vtk` wheel, which renders through Mesa's
OSMesa), never in the process that ran the pipeline: it reads the files that pipeline
wrote. Use it from your own tests:

    mgm-render render out/elephant.pvd --frame 30 --array MGM_Displacement -o frame.png
    mgm-render render out/elephant.pvd --all-frames --outdir out/png --array MGM_Displacement
    mgm-render compare frame.png Baseline/frame.png --threshold 0.002 --diff diff.png
    mgm-render render a.vtu b.vtu c.vtu d.vtu --grid 2x2 -o panels.png   # one camera, one colour range
    mgm-render render a.pvd b.pvd --grid 2x1 --labels A B --title "One motion" --colorbar \
        --array MGM_Displacement --all-frames --movie sheet.mp4            # a labelled movie

Images are deterministic: fixed size, multisampling off, a camera fixed from the bounds
of the first frame (so motion shows as motion), a fixed colour map and range.
Exit status: 0 success (or images match), 1 images differ, 2 bad usage or input.
"""
import argparse
import os
import shutil
import sys
import xml.etree.ElementTree as ElementTree

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkOSOpenGLRenderWindow")

import numpy  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkGlyph3D, vtkThreshold  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader  # noqa: E402
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor  # noqa: E402
from vtkmodules.vtkRenderingCore import (  # noqa: E402
    vtkActor, vtkColorTransferFunction, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
    vtkTextActor, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingFreeType  # noqa: E402,F401  (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401  (registers the OpenGL classes)

BACKGROUND = (0.32, 0.34, 0.43)
PALETTE = [(0.12, 0.47, 0.71), (1.0, 0.50, 0.05), (0.17, 0.63, 0.17), (0.84, 0.15, 0.16), (0.58, 0.40, 0.74),
           (0.55, 0.34, 0.29), (0.89, 0.47, 0.76), (0.50, 0.50, 0.50), (0.74, 0.74, 0.13), (0.09, 0.75, 0.81),
           # then their light companions: 20 apart before a colour comes again
           (0.68, 0.78, 0.91), (1.0, 0.73, 0.47), (0.60, 0.87, 0.54), (1.0, 0.60, 0.59), (0.77, 0.69, 0.84),
           (0.77, 0.61, 0.58), (0.97, 0.71, 0.82), (0.78, 0.78, 0.78), (0.86, 0.86, 0.55), (0.62, 0.85, 0.90)]
# Tableau's twenty categorical colours, for --categorical
UP_AXES = {  # view-up vector, and the side the front view looks from
    "x": ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "y": ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
    "z": ((0.0, 0.0, 1.0), (0.0, -1.0, 0.0)),
}
VIEWS = {"iso": (30.0, 20.0), "front": (0.0, 0.0), "side": (90.0, 0.0), "top": (0.0, 89.0)}


class UsageError(Exception):
    pass


def series_entries(path):
    """The (time, file) of each DataSet of a .pvd series, in time order; a UsageError that
    quotes what is wrong when the file is no such series."""
    try:
        root = ElementTree.parse(path).getroot()
    except (ElementTree.ParseError, UnicodeDecodeError, ValueError) as error:
        raise UsageError("%s is not a readable .pvd series (%s)" % (path, str(error)[:200]))
    entries = []
    for d in root.iter("DataSet"):
        time, name = d.get("timestep", "0"), d.get("file")
        try:
            value = float(time)
        except ValueError:
            raise UsageError("%s: a DataSet's timestep '%s' is not a number" % (path, time[:80]))
        if not name or value != value or abs(value) == float("inf"):
            raise UsageError("%s: a DataSet has %s" % (
                path, "no file attribute" if not name else "the time %s" % time[:80]))
        entries.append((value, name))
    if not entries:
        raise UsageError(path + " lists no DataSet")
    return sorted(entries, key=lambda e: e[0])


def frame_files(path):
    """The data files of a .pvd series in time order, or [path] for a single file."""
    if not os.path.isfile(path):
        raise UsageError("no such file: " + path)
    if not path.endswith(".pvd"):
        return [path]
    return [os.path.join(os.path.dirname(path), f) for _, f in series_entries(path)]


def frame_times(path):
    """The time of each frame of a .pvd series (None for a single file)."""
    if not path.endswith(".pvd"):
        return [None]
    return [t for t, _ in series_entries(path)]


def read(path):
    reader = vtkXMLGenericDataObjectReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetNumberOfPoints() == 0:
        raise UsageError("no points could be read from " + path)
    return data


def colour_map():
    """A fixed diverging blue-to-red map (Moreland's cool to warm)."""
    lut = vtkColorTransferFunction()
    lut.SetColorSpaceToDiverging()
    lut.AddRGBPoint(0.0, 0.230, 0.299, 0.754)
    lut.AddRGBPoint(1.0, 0.706, 0.016, 0.150)
    return lut


def has_array(data, name):
    return data.GetPointData().GetArray(name) is not None or data.GetCellData().GetArray(name) is not None


def is_cloud(data):
    """A point set without surface or volume cells (particles): drawn as spheres."""
    return data.IsA("vtkPolyData") and data.GetNumberOfPolys() + data.GetNumberOfStrips() == 0


def array_range(datasets, name):
    """The range of an array over the data sets (those without it, such as particles, left out)."""
    low, high = float("inf"), float("-inf")
    for data in datasets:
        array = data.GetPointData().GetArray(name) or data.GetCellData().GetArray(name)
        if array is None:
            if is_cloud(data) or len(datasets) > 1:
                continue
            raise UsageError("no point or cell array named %s" % name)
        r = array.GetRange(-1 if array.GetNumberOfComponents() > 1 else 0)
        low, high = min(low, r[0]), max(high, r[1])
    if low > high:
        raise UsageError("no data set has an array named %s" % name)
    return (low, high if high > low else low + 1.0)


class Scene:
    """One render window reused for every frame, with a camera fixed from `bounds`; panels
    left to right, top to bottom, under an optional title and above an optional colour bar."""

    TITLE, BAR = 0.13, 0.2  # strips over and under the panels, in panel heights

    def __init__(self, args, bounds, panels=(1, 1)):
        self.args = args
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        columns, rows = panels
        # text and strips scale with a panel's height, up to that of a 360-pixel panel
        self.unit = min(args.size[1], 360)
        title = int(round(self.TITLE * self.unit)) if args.title else 0
        bar = int(round(self.BAR * self.unit)) if args.colorbar else 0
        height = args.size[1] * rows + title + bar
        top, bottom = 1 - title / height, bar / height
        self.bar_height = bottom
        self.window.SetSize(args.size[0] * columns, height)
        self.window.SetNumberOfLayers(2)
        self.renderers, self.labels = [], []
        for index in range(columns * rows):  # left to right, top to bottom
            c, r = index % columns, index // columns
            renderer = vtkRenderer()
            renderer.SetBackground(*BACKGROUND)
            span = top - bottom
            renderer.SetViewport(c / columns, bottom + span * (1 - (r + 1) / rows),
                                 (c + 1) / columns, bottom + span * (1 - r / rows))
            if args.fxaa:
                renderer.UseFXAAOn()
            self.window.AddRenderer(renderer)
            self.renderers.append(renderer)
        self.renderer = self.renderers[0]
        self.bounds = args.detail or bounds  # --detail: that box fills the view
        self.lut = colour_map()
        self.overlay = vtkRenderer()  # title, labels, time and colour bar over the panels
        self.overlay.SetLayer(1)
        self.overlay.InteractiveOff()
        self.window.AddRenderer(self.overlay)
        self.bar, self.chips = None, []
        self.annotate(columns, rows, top, bottom)

    def text(self, value, x, y, size, justify="left", bold=False):
        actor = vtkTextActor()
        actor.SetInput(value)
        actor.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
        actor.SetPosition(x, y)
        style = actor.GetTextProperty()
        style.SetFontSize(max(8, int(size)))
        style.SetColor(1.0, 1.0, 1.0)
        style.SetBold(bold)
        style.SetJustification({"left": 0, "centre": 1, "right": 2}[justify])
        style.SetVerticalJustificationToTop()
        self.overlay.AddViewProp(actor)
        return actor

    def annotate(self, columns, rows, top, bottom):
        unit, height = self.unit, self.window.GetSize()[1]
        if self.args.title:
            self.text(self.args.title, 0.5, 1 - 0.015 * unit / height, 0.085 * unit, "centre", bold=True)
        for index, label in enumerate(self.args.labels or []):
            c, r = index % columns, index // columns
            x = c / columns + 0.012 / columns
            y = bottom + (top - bottom) * (1 - r / rows) - 0.02 * unit / height
            self.text(label, x, y, 0.06 * unit)
        self.time_text = None
        if self.args.show_time:
            self.time_text = self.text("", 0.99, bottom + 0.09 * unit / height, 0.055 * unit, "right")
        if self.args.colorbar and self.args.array:
            bar = vtkScalarBarActor()
            bar.SetLookupTable(self.lut)
            bar.SetOrientationToHorizontal()
            bar.SetTitle("")
            bar.SetNumberOfLabels(5)
            bar.SetLabelFormat("%-#6.3g")
            bar.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
            bar.SetPosition(0.32, 0.05 * bottom)
            bar.SetWidth(0.45)
            bar.SetHeight(0.9 * bottom)
            bar.SetUnconstrainedFontSize(True)
            for style in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
                style.SetFontSize(max(8, int(0.045 * unit)))
                style.SetColor(1.0, 1.0, 1.0)
                style.ShadowOff()
                style.ItalicOff()
            self.overlay.AddViewProp(bar)
            self.bar = bar
            # (small enough that the array's name fits left of the bar: a glyph is about 0.6 of
            # the font's size wide)
            width = self.window.GetSize()[0]
            size = min(0.05 * unit, 0.24 * width / (0.62 * max(1, len(self.args.array) + 4)))
            self.bar_title = self.text(self.args.array, 0.26, 0.45 * bottom, size, "right")

    def show_time(self, time):
        if self.time_text is not None and time is not None:
            self.time_text.SetInput("t = %.2f" % time)

    def place_camera(self, renderer=None):
        b = self.bounds
        centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        radius = 0.5 * max(1e-12, ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5)
        camera = (renderer or self.renderer).GetActiveCamera()
        camera.SetFocalPoint(*centre)
        up, front = UP_AXES[self.args.up]
        camera.SetPosition(*[c + f for c, f in zip(centre, front)])
        camera.SetViewUp(*up)
        azimuth, elevation = VIEWS[self.args.view]
        camera.Azimuth(azimuth + self.args.azimuth)
        camera.Elevation(elevation + self.args.elevation)
        camera.OrthogonalizeViewUp()
        camera.SetViewAngle(30.0)
        distance = self.args.zoom * radius / 0.2588  # sin(15 deg): the sphere fills the view
        if self.args.fit == "all":
            distance = self.args.zoom * self.framing_distance(camera, renderer or self.renderer, centre)
        camera.SetPosition(*[c - distance * d for c, d in zip(centre, camera.GetDirectionOfProjection())])
        camera.SetClippingRange(distance - 4 * radius, distance + 4 * radius)
        if camera.GetClippingRange()[0] <= 0:
            camera.SetClippingRange(distance * 1e-3, distance + 4 * radius)

    def framing_distance(self, camera, renderer, centre):
        """The distance at which the bounding box's corners just fit the viewport (with a
        5 % margin): the box seen along the camera's direction, in its right and up axes."""
        b = self.bounds
        direction = numpy.array(camera.GetDirectionOfProjection())
        up = numpy.array(camera.GetViewUp())
        right = numpy.cross(direction, up)
        corners = numpy.array([(x, y, z) for x in b[0:2] for y in b[2:4] for z in b[4:6]]) - centre
        half_width = numpy.abs(corners @ right).max()
        half_height = numpy.abs(corners @ up).max()
        depth = numpy.abs(corners @ direction).max()
        x0, y0, x1, y1 = renderer.GetViewport()
        width, height = self.window.GetSize()
        aspect = (x1 - x0) * width / max(1e-9, (y1 - y0) * height)
        tangent = numpy.tan(numpy.radians(15.0))  # half of the 30 degree view angle
        return 1.05 * max(half_height, half_width / aspect) / tangent + depth

    def draw(self, data, particles, scalar_range, out_png, time=None):
        self.add(self.renderer, data, particles, scalar_range)
        self.place_camera()
        self.show_time(time)
        self.save(out_png)

    def draw_panels(self, datasets, scalar_range, out_png, time=None):
        for renderer, data in zip(self.renderers, datasets):
            self.add(renderer, data, None, scalar_range)
            self.place_camera(renderer)
        self.show_time(time)
        self.save(out_png)

    def add(self, renderer, data, particles, scalar_range):
        renderer.RemoveAllViewProps()
        if is_cloud(data):  # a panel of particles alone
            particles, data = data, None
            self.add_particles(renderer, particles, None)
            return
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputData(data)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(surface.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        if self.args.array and has_array(data, self.args.array):
            mapper.ScalarVisibilityOn()
            mapper.SetLookupTable(self.lut)
            mapper.SetColorModeToMapScalars()
            point_array = data.GetPointData().GetArray(self.args.array) is not None
            if point_array:
                mapper.SetScalarModeToUsePointFieldData()
            else:
                mapper.SetScalarModeToUseCellFieldData()
            mapper.SelectColorArray(self.args.array)
            array = (data.GetPointData() if point_array else data.GetCellData()).GetArray(self.args.array)
            if array.GetNumberOfComponents() > 1:
                self.lut.SetVectorModeToMagnitude()
                if self.bar is not None:
                    self.bar_title.SetInput("|%s|" % self.args.array)
            lo, hi = scalar_range
            self.lut.RemoveAllPoints()
            if self.args.categorical:  # one colour per integer value: ids, labels
                lo, hi = round(lo) - 0.5, round(hi) + 0.5
                values = list(range(round(lo + 0.5), round(hi + 0.5)))
                for k, v in enumerate(values):
                    colour = PALETTE[k % len(PALETTE)]
                    self.lut.AddRGBPoint(v - 0.5, *colour)
                    self.lut.AddRGBPoint(v + 0.499, *colour)
                if self.bar is not None and not self.chips:
                    # each colour named over its chip of the bar
                    self.bar.SetNumberOfLabels(0)
                    x, width = self.bar.GetPosition()[0], self.bar.GetWidth()
                    y = self.bar.GetPosition()[1] + self.bar.GetHeight()
                    for k, v in enumerate(values):
                        self.chips.append(self.text(str(v), x + width * (k + 0.5) / len(values), y,
                                                    0.045 * self.unit, "centre"))
            else:
                self.lut.AddRGBPoint(lo, 0.230, 0.299, 0.754)
                self.lut.AddRGBPoint(hi, 0.706, 0.016, 0.150)
            mapper.SetScalarRange(lo, hi)
        else:
            mapper.ScalarVisibilityOff()
            actor.GetProperty().SetColor(0.85, 0.85, 0.80)
        if self.args.edges:
            actor.GetProperty().EdgeVisibilityOn()
            actor.GetProperty().SetEdgeColor(0.1, 0.1, 0.1)
        renderer.AddActor(actor)
        crack_array = next((name for name in ("MGM_CrackFace", "MGM_SkinMaterial")
                            if data.GetCellData().GetArray(name) is not None), None)
        cracks = data.GetCellData().GetArray(crack_array) if self.args.cracks and crack_array else None
        if cracks is not None:
            # the crack faces of MGM Tear's fragment surfaces, opaque inside the translucent rest
            inside = vtkThreshold()
            inside.SetInputData(data)
            inside.SetInputArrayToProcess(0, 0, 0, 1, crack_array)  # cell data
            inside.SetUpperThreshold(0.5)
            inside.SetThresholdFunction(vtkThreshold.THRESHOLD_UPPER)
            crack_surface = vtkDataSetSurfaceFilter()
            crack_surface.SetInputConnection(inside.GetOutputPort())
            crack_mapper = vtkPolyDataMapper()
            crack_mapper.SetInputConnection(crack_surface.GetOutputPort())
            crack_mapper.ScalarVisibilityOff()
            crack_actor = vtkActor()
            crack_actor.SetMapper(crack_mapper)
            crack_actor.GetProperty().SetColor(0.85, 0.15, 0.10)
            renderer.AddActor(crack_actor)
            actor.GetProperty().SetOpacity(self.args.opacity)
        if particles is not None:
            self.add_particles(renderer, particles, actor)

    def add_particles(self, renderer, particles, mesh_actor):
        """Particles as spheres (1.2 % of the scene, at most a sixth of their spacing), the
        mesh made translucent around them."""
        sphere = vtkSphereSource()
        b = self.bounds
        radius = 0.012 * max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
        points = numpy_support.vtk_to_numpy(particles.GetPoints().GetData()).astype(float)[:2000]
        if len(points) > 1:
            d = numpy.linalg.norm(points[:, None] - points[None], axis=2)
            numpy.fill_diagonal(d, numpy.inf)
            nearest = numpy.median(d.min(axis=1))
            if nearest > 0:
                radius = min(radius, nearest / 6)
        sphere.SetRadius(radius)
        glyphs = vtkGlyph3D()
        glyphs.SetInputData(particles)
        glyphs.SetSourceConnection(sphere.GetOutputPort())
        glyphs.ScalingOff()
        glyph_mapper = vtkPolyDataMapper()
        glyph_mapper.SetInputConnection(glyphs.GetOutputPort())
        glyph_mapper.ScalarVisibilityOff()
        glyph_actor = vtkActor()
        glyph_actor.SetMapper(glyph_mapper)
        glyph_actor.GetProperty().SetColor(0.6, 1.0, 0.3)  # lime: in neither colour map
        renderer.AddActor(glyph_actor)
        if mesh_actor is not None:
            mesh_actor.GetProperty().SetOpacity(self.args.opacity)

    def save(self, out_png):
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(out_png)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()


def render(args):
    if len(args.input) > 1 or args.grid:
        return render_panels(args)
    args.input = args.input[0]
    files = frame_files(args.input)
    particle_files = frame_files(args.particles) if args.particles else None
    if args.all_frames:
        indices = list(range(len(files)))
    else:
        if not -len(files) <= args.frame < len(files):
            raise UsageError("frame %d is out of range: %s has %d frames" % (args.frame, args.input, len(files)))
        indices = [args.frame % len(files)]
    frames = {i: read(files[i]) for i in indices}
    times = frame_times(args.input)
    scalar_range = tuple(args.range) if args.range else (
        array_range(frames.values(), args.array) if args.array else None)
    scene = Scene(args, camera_bounds(args, files, indices, frames))
    written = []
    for i in indices:
        particles = read(particle_files[min(i, len(particle_files) - 1)]) if particle_files else None
        if args.all_frames:
            os.makedirs(args.outdir, exist_ok=True)
            out_png = os.path.join(args.outdir, "%s_%04d.png" % (args.prefix, i))
        else:
            out_png = args.output
        time = args.time if args.time is not None else (times[i] if i < len(times) else None)
        scene.draw(frames[i], particles, scalar_range, out_png, time)
        written.append(out_png)
    print("rendered %d frame(s): %s%s" % (len(written), written[0], " ... " + written[-1] if len(written) > 1 else ""))
    return write_movie(args, written)


def union_bounds(datasets):
    b = [float("inf"), float("-inf")] * 3
    for data in datasets:
        d = data.GetBounds()
        b = [min(b[k], d[k]) if k % 2 == 0 else max(b[k], d[k]) for k in range(6)]
    return b


def camera_bounds(args, files, indices, frames):
    """--fit first: the camera of the first frame (motion shows as motion); all: of every
    frame shown, so that nothing leaves the image."""
    if args.fit == "all":
        return union_bounds(frames.values())
    return (frames[0] if 0 in frames else read(files[0])).GetBounds()


def write_movie(args, pngs):
    """--movie out.mp4 [out.gif]: the frames rendered, in order (imageio; H.264 through
    Debian's ffmpeg where it is installed, else imageio-ffmpeg's own; GIF through Pillow)."""
    if shutil.which("ffmpeg"):
        os.environ.setdefault("IMAGEIO_FFMPEG_EXE", shutil.which("ffmpeg"))
    import imageio.v2 as imageio
    images = [imageio.imread(png) for png in pngs] if args.movie else []
    for movie in args.movie or []:
        if movie.endswith(".gif"):
            imageio.mimsave(movie, images, duration=1000.0 / args.fps, loop=0)  # ms per frame
        else:
            # H.264 needs even sizes; the frames are padded by one pixel where they are odd
            even = [numpy.pad(i, ((0, i.shape[0] % 2), (0, i.shape[1] % 2), (0, 0)), mode="edge") for i in images]
            imageio.mimsave(movie, even, fps=args.fps, macro_block_size=1)
        print("movie of %d frames: %s" % (len(images), movie))
    return 0


def render_panels(args):
    """Several files side by side (--grid COLUMNSxROWS): one camera, one colour range; with
    --all-frames, every frame of the series (the last one repeated where a series is short)."""
    try:
        columns, rows = (int(v) for v in (args.grid or "%dx1" % len(args.input)).lower().split("x"))
    except ValueError:
        raise UsageError("--grid is COLUMNSxROWS, e.g. 2x3")
    if columns * rows < len(args.input):
        raise UsageError("--grid %s has %d panels for %d inputs" % (args.grid, columns * rows, len(args.input)))
    if args.labels and len(args.labels) != len(args.input):
        raise UsageError("%d --labels for %d inputs" % (len(args.labels), len(args.input)))
    series = [frame_files(path) for path in args.input]
    count = max(len(files) for files in series)
    indices = list(range(count)) if args.all_frames else [args.frame % count]
    frames = {i: [read(files[min(i, len(files) - 1)]) for files in series] for i in indices}
    shown = [data for datasets in frames.values() for data in datasets]
    scalar_range = tuple(args.range) if args.range else (array_range(shown, args.array) if args.array else None)
    bounds = union_bounds(shown) if args.fit == "all" else read(series[0][0]).GetBounds()
    scene = Scene(args, bounds, (columns, rows))
    times = frame_times(args.input[0])
    written = []
    for i in indices:
        out_png = args.output
        if args.all_frames:
            os.makedirs(args.outdir, exist_ok=True)
            out_png = os.path.join(args.outdir, "%s_%04d.png" % (args.prefix, i))
        time = args.time if args.time is not None else times[min(i, len(times) - 1)]
        scene.draw_panels(frames[i], scalar_range, out_png, time)
        written.append(out_png)
    print("rendered %d panels x %d frame(s): %s" % (len(args.input), len(written), written[-1]))
    return write_movie(args, written)


def load_png(path):
    if not os.path.isfile(path):
        raise UsageError("no such image: " + path)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    pixels = numpy_support.vtk_to_numpy(scalars).reshape(ny, nx, -1)[:, :, :3].astype(numpy.int16)
    return pixels


def save_png(pixels, path):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    ny, nx, _ = pixels.shape
    image = vtkImageData()
    image.SetDimensions(nx, ny, 1)
    array = numpy_support.numpy_to_vtk(pixels.reshape(-1, 3).astype(numpy.uint8), deep=True)
    image.GetPointData().SetScalars(array)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def compare(args):
    image, baseline = load_png(args.image), load_png(args.baseline)
    if image.shape != baseline.shape:
        print("compare: %s is %dx%d but the baseline %s is %dx%d: FAIL" % (
            args.image, image.shape[1], image.shape[0], args.baseline, baseline.shape[1], baseline.shape[0]))
        return 1
    difference = numpy.abs(image - baseline).max(axis=2)
    fraction = float((difference > args.pixel_tolerance).mean())
    passed = fraction <= args.threshold
    if args.diff:
        save_png(numpy.clip(numpy.abs(image - baseline) * 4, 0, 255), args.diff)
    print("compare: %.5f of the pixels differ by more than %d (threshold %.5f): %s" % (
        fraction, args.pixel_tolerance, args.threshold, "pass" if passed else "FAIL"))
    return 0 if passed else 1


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    r = commands.add_parser("render", help="render a .vtu/.vtp file or .pvd frames to PNG")
    r.add_argument("input", nargs="+", help="a file or .pvd series; several with --grid for panels")
    r.add_argument("--grid", help="COLUMNSxROWS: the inputs as panels of one image, left to right, top to bottom")
    r.add_argument("-o", "--output", default="frame.png")
    r.add_argument("--frame", type=int, default=0, help="frame index of a .pvd series (negative from the end)")
    r.add_argument("--all-frames", action="store_true", help="render every frame into --outdir")
    r.add_argument("--outdir", default="frames")
    r.add_argument("--prefix", default="frame")
    r.add_argument("--array", help="point (else cell) array to colour by; vectors by magnitude")
    r.add_argument("--range", type=float, nargs=2, metavar=("LOW", "HIGH"), help="fixed colour range")
    r.add_argument("--particles", help=".vtp/.pvd particles drawn as red spheres, frame by frame")
    r.add_argument("--cracks", action="store_true",
                   help="MGM Tear's fragment surfaces, or MGM Skin's output: draw the crack faces (MGM_CrackFace, "
                        "or MGM_SkinMaterial = 1: caps and inner cracks) opaque, the rest translucent")
    r.add_argument("--opacity", type=float, default=0.6, help="mesh opacity when particles or cracks are drawn")
    r.add_argument("--size", type=int, nargs=2, default=(480, 360), metavar=("W", "H"), help="of one panel")
    r.add_argument("--view", choices=sorted(VIEWS), default="iso")
    r.add_argument("--up", choices=sorted(UP_AXES), default="z", help="the data's up axis")
    r.add_argument("--azimuth", type=float, default=0.0)
    r.add_argument("--elevation", type=float, default=0.0)
    r.add_argument("--zoom", type=float, default=1.0, help="> 1 moves the camera away")
    r.add_argument("--detail", type=float, nargs=6, metavar=("X0", "X1", "Y0", "Y1", "Z0", "Z1"),
                   help="frame this box instead of the data's bounds (a detail)")
    r.add_argument("--edges", action="store_true", help="draw the surface's cell edges")
    r.add_argument("--title", help="a title over the image")
    r.add_argument("--labels", nargs="+", help="a title per panel (as many as inputs)")
    r.add_argument("--colorbar", action="store_true", help="a colour bar of --array under the panels")
    r.add_argument("--categorical", action="store_true", help="one colour per integer value of --array (ids)")
    r.add_argument("--show-time", action="store_true", help="the frame's time (of a .pvd series, or --time)")
    r.add_argument("--time", type=float, help="the time --show-time shows for files that have none (a still)")
    r.add_argument("--fxaa", action="store_true", help="anti-aliased edges (FXAA)")
    r.add_argument("--fit", choices=("first", "all"), default="first",
                   help="the camera from the first frame (default) or from every frame shown")
    r.add_argument("--movie", nargs="+", help="with --all-frames: also write the frames as movies (.mp4, .gif)")
    r.add_argument("--fps", type=float, default=12.0, help="frames per second of --movie")
    c = commands.add_parser("compare", help="compare an image with a baseline")
    c.add_argument("image")
    c.add_argument("baseline")
    c.add_argument("--threshold", type=float, default=0.002, help="largest fraction of differing pixels")
    c.add_argument("--pixel-tolerance", type=int, default=24, help="largest per-channel difference (0-255) of a matching pixel")
    c.add_argument("--diff", help="write the amplified difference image here")
    args = parser.parse_args(argv)
    try:
        return render(args) if args.command == "render" else compare(args)
    except UsageError as error:
        print("mgm-render: " + str(error), file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
