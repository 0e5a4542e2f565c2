# SPDX-License-Identifier: GPL-3.0-or-later
"""All the benchmarks in one table: each work through the vtkMGM* filter (the wall time of
Update / UpdateTimeStep on a vtkUnstructuredGrid, as a VTK script calls it), beside the
core alone (the benchmark executables of this folder, run here) and a peer measured in
the same run; medians; each line says its goal and whether it holds.

    python3 Testing/Benchmark/mgm_benchmarks.py --build build [--quick]

(scripts/benchmarks.sh runs it with the build's environment). --quick: small sizes, one
run each, no slow peers: a check that everything runs, not figures to report.
"""
import argparse
import os
import platform
import re
import subprocess
import sys
import tempfile
import time

import numpy
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkPolyData, vtkUnstructuredGrid

import mgm

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "Support"))
from meshes import mesh_of  # noqa: E402
from mgm_testing import producer  # noqa: E402

SCRATCH = tempfile.TemporaryDirectory(prefix="mgm-benchmarks-")  # the motions read back as CSV
ROWS = []


def median_ms(run, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(1e3 * (time.perf_counter() - start))
    return sorted(times)[len(times) // 2]


def row(work, filter_ms, core_ms, peer_ms, goal, holds):
    ratio = peer_ms / filter_ms if peer_ms and filter_ms else None
    ROWS.append((work, filter_ms, core_ms, peer_ms, ratio, goal, holds))


def cloud(points):
    p = vtkPoints()
    p.SetData(numpy_support.numpy_to_vtk(numpy.ascontiguousarray(points), deep=1))
    poly = vtkPolyData()
    poly.SetPoints(p)
    return poly


def core_figures(build, name, args, patterns):
    """Run a core benchmark executable and read its figures (ms) by regular expression."""
    exe = os.path.join(build, "bin", name)
    out = subprocess.run([exe] + args, capture_output=True, text=True, check=True).stdout
    found = {}
    for key, pattern in patterns.items():
        m = re.search(pattern, out)
        found[key] = float(m.group(1)) if m else None
    return found


def flood(build, quick, repeats):
    n = (10, 10, 10) if quick else (26, 26, 25)
    grid = mesh_of(VTK_TETRA, n)
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData())
    g = numpy.random.default_rng(12)
    lo, hi = points.min(axis=0), points.max(axis=0)
    mesh = producer(grid)
    source = producer(cloud(g.uniform(lo, hi, (8, 3))))
    f = mgm.vtkMGMFlood()
    f.SetInputConnection(mesh.GetOutputPort())
    f.SetSourceConnection(source.GetOutputPort())
    f.SetMetricToTopological()
    f.Update()

    def new_particles():
        source.SetOutput(cloud(g.uniform(lo, hi, (8, 3))))
        f.Update()

    # a few milliseconds each: many runs, so that the median stands against a busy host
    many = 4 * repeats + 1
    kept = median_ms(new_particles, many)

    copies = []  # the new meshes, made before the clock runs
    for _ in range(2 * repeats + 1):
        copies.append(vtkUnstructuredGrid())
        copies[-1].DeepCopy(grid)

    def new_mesh():
        f.SetInputData(0, copies.pop())
        f.Update()

    fresh = median_ms(new_mesh, len(copies))
    f.SetMetricToGeometric()
    geometric = median_ms(new_particles, many)
    # the peer: scipy's dijkstra on the same vertex graph (unit weights), from the same roots
    cells = numpy_support.vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    pairs = numpy.vstack([cells[:, [a, b]] for a in range(4) for b in range(4) if a != b])
    pairs = numpy.unique(pairs, axis=0)
    graph = csr_matrix((numpy.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(points),) * 2)
    particles = numpy_support.vtk_to_numpy(source.GetOutputDataObject(0).GetPoints().GetData())
    roots = [int(numpy.argmin(numpy.linalg.norm(points - p, axis=1))) for p in particles]
    scipy_ms = median_ms(lambda: dijkstra(graph, directed=True, indices=roots), repeats)
    core = core_figures(build, "MGMBenchmarkFlood", ["--quick"] if quick else [],
                        {"flood": r"topological full flood\s+([\d.]+) ms", "graph": r"graph build \(adjacency\)\s+([\d.]+)",
                         "geometric": r"geometric flood\s+([\d.]+) ms",
                         "large_graph": r"(?s)1000 particles.*?graph build \(adjacency\)\s+([\d.]+)",
                         "large_flood": r"(?s)1000 particles.*?topological flood\s+([\d.]+) ms",
                         "large_memory": r"(?s)1000 particles.*?peak memory ([\d.]+) MiB"})
    cells_text = "%dk tets x 8" % (grid.GetNumberOfCells() // 1000)
    row("flood topological, graph kept, " + cells_text, kept, core["flood"], scipy_ms,
        "<= 10 ms, >= 5x scipy", kept <= 10 and scipy_ms / kept >= 5)
    row("flood topological, new mesh, " + cells_text, fresh,
        (core["flood"] or 0) + (core["graph"] or 0) or None, None, "<= 25 ms", fresh <= 25)
    row("flood geometric, " + cells_text, geometric, core["geometric"], None, "<= 2 ms", geometric <= 2)
    if core["large_graph"] and core["large_flood"]:
        total = core["large_graph"] + core["large_flood"]
        row("flood topological, 1M tets x 1000, graph included (peak %.0f MiB)" % core["large_memory"], None, total,
            None, "<= 1000 ms, <= 400 MiB (core)", total <= 1000 and core["large_memory"] <= 400)


def motion_chain(n_vertices, n_particles, frames, seed):
    g = numpy.random.default_rng(seed)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(cloud(g.uniform(0, 10, (n_vertices, 3))).GetPoints())
    connectivity = numpy.arange(4 * (n_vertices // 4), dtype=numpy.int64)
    offsets = numpy.arange(0, connectivity.size + 1, 4, dtype=numpy.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(offsets, deep=1),
                  numpy_support.numpy_to_vtkIdTypeArray(connectivity, deep=1))
    grid.SetCells(VTK_TETRA, cells)
    rest = g.uniform(0, 10, (n_particles, 3))
    return producer(grid), csv_motion([rest + 0.05 * k * g.standard_normal(rest.shape) for k in range(frames)])


def csv_motion(positions):
    """The frames as a script gives them: a motion CSV (exact digits) read by the MGM Particle
    Reader, which keeps the frames, so a frame's particles cost a copy of them."""
    path = os.path.join(SCRATCH.name, "motion-%d.csv" % len(os.listdir(SCRATCH.name)))
    with open(path, "w") as csv:
        csv.write("time,id,x,y,z\n")
        for frame, points in enumerate(positions):
            csv.writelines("%d,%d,%.17g,%.17g,%.17g\n" % (frame, i, *p) for i, p in enumerate(points))
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(path)
    return reader


def frame_median(motion_map, frames, quick):
    """The median time of UpdateTimeStep over the frames after the rest one (twice over)."""
    motion_map.UpdateTimeStep(0)
    times = []
    for step in list(range(1, frames)) * (1 if quick else 2):
        start = time.perf_counter()
        motion_map.UpdateTimeStep(step)
        times.append(1e3 * (time.perf_counter() - start))
    return sorted(times)[len(times) // 2]


def motion_map(build, quick, repeats):
    frames = 4 if quick else 12
    mesh, motion = motion_chain(100000 if quick else 1000000, 1000, frames, 21)
    f = mgm.vtkMGMFlood()
    f.SetInputConnection(mesh.GetOutputPort())
    f.SetSourceConnection(motion.GetOutputPort())
    f.SetMaximumNumberOfParticles(4)
    s = mgm.vtkMGMFilter()
    s.SetInputConnection(f.GetOutputPort())
    s.SetSourceConnection(motion.GetOutputPort())
    s.SetModeToCount()
    s.SetCount(4)
    m = mgm.vtkMGMMotionMap()
    m.SetInputConnection(s.GetOutputPort())
    m.SetSourceConnection(motion.GetOutputPort())
    m.SetMethodToWeightedMean()
    kernel = mgm.vtkMGMGaussianKernel()
    kernel.SetShapeParameter(0.5)
    m.SetKernel(kernel)
    per_frame = frame_median(m, frames, quick)
    core = {} if quick else core_figures(build, "MGMBenchmarkMotionMap", [], {
        "mgm": r"MGM\s+([\d.]+) ms per frame \(target", "interpolator": r"vtkPointInterpolator\s+([\d.]+) ms",
        "bandwidth": r"copy bandwidth \(([\d.]+) GB/s\)", "rbf": r"MGM\s+([\d.]+) ms per frame \(\d+ ms once",
        "tps": r"vtkThinPlateSplineTransform\s+([\d.]+) ms", "clusters": r"RBF \(gaussian, affine\)\s+([\d.]+) ms",
        "rigid": r"ShapeMatching \(rigid \)\s+([\d.]+) ms", "linear": r"ShapeMatching \(linear\)\s+([\d.]+) ms"})
    size = "100k" if quick else "1M"
    # the copy-bandwidth limit: 184 bytes a vertex (the product's reads and writes) at the
    # machine's copy bandwidth
    limit = 184e-6 * (1e5 if quick else 1e6) / core["bandwidth"] if core.get("bandwidth") else None
    row("motion map weighted mean, %s vertices, K = 4" % size, per_frame, core.get("mgm"), core.get("interpolator"),
        "<= 10 ms, <= 1.5x copy limit" + (" (%.1f ms)" % limit if limit else ""),
        per_frame <= 10 and (limit is None or per_frame <= 1.5 * limit))
    # global thin-plate RBF: every vertex driven by all 30 particles, one cluster
    mesh, motion = motion_chain(20000 if quick else 100000, 30, frames, 22)
    f.SetInputConnection(mesh.GetOutputPort())
    for stage in (f, s, m):
        stage.SetSourceConnection(motion.GetOutputPort())
    f.SetMaximumNumberOfParticles(30)
    s.SetCount(30)
    m.SetMethodToRBF()
    m.SetKernel(mgm.vtkMGMThinPlateSplineKernel())
    rbf = frame_median(m, frames, quick)
    row("RBF thin plate, global, %s vertices x 30" % ("20k" if quick else "100k"), rbf, core.get("rbf"),
        core.get("tps"), "<= 5 ms, >= 25x TPS transform",
        rbf <= 5 and (not core.get("tps") or core["tps"] / rbf >= 25))
    for key, work, goal in (("clusters", "RBF per cluster, 100k vertices, 1000 clusters of 8", 4),
                            ("rigid", "shape matching rigid, same clusters", 5),
                            ("linear", "shape matching linear, same clusters", 5)):
        if core.get(key):
            row(work, None, core[key], None, "<= %d ms (core)" % goal, core[key] <= goal)


def mass_interaction(build, quick):
    side = 12 if quick else 37
    steps = 50 if quick else 1000  # as the core benchmark: the network is built once per run
    source = mgm.vtkMGMMassInteractionSource()
    source.SetScenarioToPullApart()
    source.SetBounds(0, side - 1, 0, side - 1, 0, side - 1)
    source.SetLatticeSpacing(1.0)
    source.SetStepsPerOutput(steps // 10)
    source.SetNumberOfOutputs(11)
    source.SetTimeStep(0.002)
    def simulate():
        source.Modified()  # the whole run again, not the kept one
        source.Update()

    seconds = median_ms(simulate, 1 if quick else 3) / 1e3
    links = source.GetOutput().GetNumberOfLines() + source.GetOutput().GetFieldData().GetArray(
        "BrokenLinks").GetNumberOfTuples()
    rate = links * steps / seconds / 1e6
    core = core_figures(build, "MGMBenchmarkMassInteraction", ["--quick"] if quick else [],
                        {"rate": r"([\d.]+) M link updates per second", "busy": r"([\d.]+)x the time alone"})
    row("mass interaction, %dk masses, %dk links (M link updates/s)" % (side ** 3 // 1000, links // 1000),
        rate, core["rate"], None, ">= 120 M/s", rate >= 120)
    if core["busy"]:
        row("mass interaction, another process busy (x the time alone)", None, core["busy"], None,
            "<= 2x (core)", core["busy"] <= 2)


def tear(build, quick):
    if quick:
        return
    core = core_figures(build, "MGMBenchmarkTear", [], {
        "large": r"105456\s+8\s+([\d.]+)\s+1408", "small100k": r"105456\s+4\s+([\d.]+)\s+128",
        "small1M": r"998250\s+4\s+([\d.]+)\s+128"})
    if core["large"]:
        row("tear, 100k cells, 1408-point region (us per point)", None, 1e3 * core["large"] / 1408, None,
            "<= 5 us", 1e3 * core["large"] / 1408 <= 5)
    for key, work in (("small100k", "tear, 100k cells, 128-point event"), ("small1M", "tear, 1M cells, 128-point event")):
        if core[key]:
            row(work, None, core[key], None, "<= 2 ms (core)", core[key] <= 2)


def skin(quick, repeats):
    """MGM Skin: binding a sphere of ~1M vertices inside a ~1M-tetrahedron box (the first
    Update), then a frame (the mesh moved: UpdateTimeStep), against copying the same bytes
    with numpy."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkFiltersCore import vtkAppendFilter
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    cubes = 20 if quick else 58
    image = vtkImageData()
    image.SetDimensions(cubes + 1, cubes + 1, cubes + 1)
    tetrahedra = vtkDataSetTriangleFilter()
    tetrahedra.SetInputData(image)
    tetrahedra.TetrahedraOnlyOn()
    as_grid = vtkAppendFilter()
    as_grid.SetInputConnection(tetrahedra.GetOutputPort())
    as_grid.Update()
    grid = vtkUnstructuredGrid()
    grid.DeepCopy(as_grid.GetOutput())
    rest = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    resolution = 100 if quick else 1000
    sphere = vtkSphereSource()
    sphere.SetCenter(cubes / 2, cubes / 2, cubes / 2)
    sphere.SetRadius(0.45 * cubes)
    sphere.SetThetaResolution(resolution)
    sphere.SetPhiResolution(resolution)
    sphere.Update()
    surface = sphere.GetOutput()

    def moved_by(t):
        a = numpy.eye(3) + t * numpy.array([[0.02, 0.01, 0.0], [0.0, -0.01, 0.02], [0.01, 0.0, 0.01]])
        moved = rest @ a.T + t
        grid.GetPoints().SetData(numpy_support.numpy_to_vtk(moved, deep=1))
        displacement = numpy_support.numpy_to_vtk(moved - rest, deep=1)
        displacement.SetName("MGM_Displacement")
        grid.GetPointData().AddArray(displacement)
        grid.Modified()
    moved_by(0.0)
    mesh, skin_source = producer(grid), producer(surface)
    s = mgm.vtkMGMSkin()
    s.SetInputConnection(0, mesh.GetOutputPort())
    s.SetSurfaceConnection(skin_source.GetOutputPort())
    start = time.perf_counter()
    s.Update()
    bind_ms = 1e3 * (time.perf_counter() - start)
    vertices, cells = surface.GetNumberOfPoints(), grid.GetNumberOfCells()
    row("skin: bind %d vertices in %d tetrahedra" % (vertices, cells), bind_ms, None, None, "<= 1000 ms",
        bind_ms <= 1000)
    frames = []
    for k in range(repeats * 3):
        moved_by(0.1 * (k + 1))  # (not timed: the mesh's own frame)
        start = time.perf_counter()
        s.Update()
        frames.append(1e3 * (time.perf_counter() - start))
    frame_ms = sorted(frames)[len(frames) // 2]
    data = numpy_support.vtk_to_numpy(s.GetOutput().GetPoints().GetData())
    copy_ms = median_ms(lambda: data.copy(), repeats * 3)
    row("skin: a frame of %d vertices (peer: numpy copy of its points)" % vertices, frame_ms, None, copy_ms,
        "<= 10 ms", frame_ms <= 10)


def live(quick, repeats, n=None):
    """Playback with tears on (issue "live in ParaView"): ParaView's Wavelet tetrahedralized,
    the built-in model's Twist in it, MGM Mapping (MKN04, tears on): the first update, frames
    forward, jumps back and across, and a change of K, of the metric, of the method and of
    the tear threshold (each updated at the last time), against reading the same frame
    baked to a .vtu (what ParaView plays otherwise). n: the Wavelet's cells per side (40:
    69k points; 100: 1M)."""
    from vtkmodules.vtkFiltersCore import vtkAppendFilter
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter
    n = n or (20 if quick else 40)
    wavelet = vtkRTAnalyticSource()
    wavelet.SetWholeExtent(0, n, 0, n, 0, n)
    tetrahedra = vtkDataSetTriangleFilter()
    tetrahedra.SetInputConnection(wavelet.GetOutputPort())
    tetrahedra.TetrahedraOnlyOn()
    grid = vtkAppendFilter()
    grid.SetInputConnection(tetrahedra.GetOutputPort())
    grid.Update()
    model = mgm.vtkMGMMassInteractionSource()
    model.SetInputConnection(grid.GetOutputPort())
    model.SetScenarioToTwist()
    model.SetLatticeSpacing(n / 8)
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(0, grid.GetOutputPort())
    mapping.SetInputConnection(1, model.GetOutputPort())
    mapping.SetPreset("MKN04")
    mapping.SetTear(True)
    if n > 60:  # (a mesh of 1 GiB: the checkpoints may hold 4 GiB, a sixth of this machine)
        mapping.SetCheckpointMemory(4096)
    times = mgm.time_steps(model)
    start = time.perf_counter()
    mapping.UpdateTimeStep(times[0])  # (the flood and the rest, once)
    first_ms = 1e3 * (time.perf_counter() - start)
    forward = []
    for t in times[1:]:
        start = time.perf_counter()
        mapping.UpdateTimeStep(t)
        forward.append(1e3 * (time.perf_counter() - start))
    frame_ms = sorted(forward)[len(forward) // 2]
    backward = []  # scrubbing back, three frames at a time, then jumps across the run
    for k in list(range(len(times) - 2, 0, -3)) + [len(times) - 1, 1, len(times) // 2, len(times) - 4, 0]:
        start = time.perf_counter()
        mapping.UpdateTimeStep(times[k])
        backward.append(1e3 * (time.perf_counter() - start))
    jump_ms = sorted(backward)[len(backward) // 2]
    baked = os.path.join(SCRATCH.name, "baked.vtu")
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(baked)
    writer.SetInputData(mapping.GetOutput())
    writer.SetDataModeToAppended()
    writer.Write()

    def read():
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(baked)
        reader.Update()
    read_ms = median_ms(read, repeats)
    out = mapping.GetOutput()
    row("live: a frame forward, tears on (MKN04), %dk points / %dk cells (peer: reading it from .vtu)" % (
        out.GetNumberOfPoints() // 1000, out.GetNumberOfCells() // 1000), frame_ms, None, read_ms,
        "<= the read", frame_ms <= read_ms)
    row("live: a jump back or across the run, tears on (peer: a frame forward)", jump_ms, None, frame_ms,
        "<= 2x forward", jump_ms <= 2 * frame_ms)
    row("live: the first update (flood, filter, rest) (peer: the baked read)", first_ms, None, read_ms, "-", True)
    for work, change in (("K 16 -> 12", lambda: mapping.SetMaximumNumberOfParticles(12)),
                         ("metric -> topological", lambda: mapping.SetMetric(1)),
                         ("method -> weighted mean", lambda: mapping.SetMethod(2)),
                         ("elongation threshold -> 1.6", lambda: mapping.SetElongationThreshold(1.6))):
        mapping.UpdateTimeStep(times[-1])
        change()
        start = time.perf_counter()
        mapping.UpdateTimeStep(times[-1])
        change_ms = 1e3 * (time.perf_counter() - start)
        row("live: a change of %s, at the last frame (peer: the baked read)" % work, change_ms, None, read_ms,
            "<= 1000 ms", change_ms <= 1000)


def print_table():
    def cell(x, fmt="%.2f"):
        return "-" if x is None else fmt % x
    header = ("work", "filter", "core", "peer", "peer/filter", "goal", "holds")
    lines = [header] + [(w, cell(f), cell(c), cell(p), cell(r, "%.1fx"), g, "yes" if h else "NO")
                        for w, f, c, p, r, g, h in ROWS]
    widths = [max(len(line[k]) for line in lines) for k in range(len(header))]
    for i, line in enumerate(lines):
        print("  ".join(text.ljust(widths[k]) for k, text in enumerate(line)))
        if i == 0:
            print("  ".join("-" * w for w in widths))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.environ.get("MGM_BUILD_DIR", "build"))
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--live-size", type=int, default=None,
                        help="the live work's Wavelet, cells per side (default 40: 69k points; 100: 1M)")
    parser.add_argument("--only", nargs="+", choices=["flood", "motion", "mass", "tear", "skin", "live"],
                        default=["flood", "motion", "mass", "tear", "skin", "live"],
                        help="some of the works (default: all)")
    args = parser.parse_args()
    model = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")),
                 platform.processor())
    print("MGM benchmarks: %s, %d cores, %s; times in ms (medians), peers in the same run" % (
        model, os.cpu_count(), time.strftime("%Y-%m-%d")))
    repeats = 1 if args.quick else 7
    works = {"flood": lambda: flood(args.build, args.quick, repeats),
             "motion": lambda: motion_map(args.build, args.quick, repeats),
             "mass": lambda: mass_interaction(args.build, args.quick), "tear": lambda: tear(args.build, args.quick),
             "skin": lambda: skin(args.quick, repeats), "live": lambda: live(args.quick, repeats, args.live_size)}
    for name in args.only:
        works[name]()
    print_table()


if __name__ == "__main__":
    main()
