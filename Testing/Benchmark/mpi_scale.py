# SPDX-License-Identifier: GPL-3.0-or-later
"""The stages over MPI ranks: a ~1M-tetrahedron box (ParaView's Wavelet source,
tetrahedralized, split over the ranks by the source itself, numbered by Generate Global
Ids) flooded topologically from 1,000 particles (K = 8), then 100 frames of the weighted-mean
motion map (K = 4). Per rank count: the flood with its graph, the re-flood (graph kept,
median of 5), the trade's rounds and the bytes the first rank received, and the time per
frame.

    python3 Testing/Benchmark/mpi_scale.py [--ranks 1 2 4] [--cells 1000000] [--frames 100] [--volumes]
    python3 Testing/Benchmark/mpi_scale.py --tear [--ranks 1 2 4] [--cells 1000000] [--frames 20]

(--volumes: the flood's nodes are the tetrahedra, its arcs their faces; the motion map then
runs on the vertices' nearest particles.)

--tear: the same box torn instead: a block of 18 particles in the middle pulled apart
(its upper layer moving up), so that cracks open inside the volume, torn by MGM Tear
(elongation above 1.3) after the weighted-mean motion map. Per rank count: the first
step (the pieces made ready to tear), the steps with tears and without (medians), the
bytes rank 0 received for them (medians; and the most of a step with tears: the step
whose tears cut the block off the rest visits the areas of all particles), the tears, the torn mesh's points, and rank 0's peak memory (and before the
tear's first step).

runs `mpirun -np N pvbatch --mpi` on this file for each N (PV_PLUGIN_PATH set from
--build) and prints one table; more ranks than cores are oversubscribed (then the times
show the trade's cost, not a speed-up).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def pulled_block(args, n):
    """The tear's motion: a lattice of particles, a block of 2 x 3 x 3 in the middle whose
    upper layer moves up by a fifth of the spacing a frame."""
    side = round(args.particles ** (1.0 / 3.0))
    spacing = n / side
    middle = side // 2
    with open(args.motion, "w") as out:
        out.write("time,id,x,y,z\n")
        for f in range(args.frames):
            p = 0
            for i in range(side):
                for j in range(side):
                    for k in range(side):
                        lifted = i in (middle - 1, middle) and j == middle + 1 and k in range(middle - 1, middle + 2)
                        y = (j + 0.5) * spacing + (0.2 * spacing * f if lifted else 0.0)
                        out.write("%g,%d,%.9g,%.9g,%.9g\n" % (0.04 * f, p, (i + 0.5) * spacing, y, (k + 0.5) * spacing))
                        p += 1


def tear_worker(args):
    sys.path.insert(0, os.path.join(args.build, "lib", "python%d.%d" % sys.version_info[:2], "site-packages"))
    import resource
    import mgm  # noqa: F401  (the tear's own getters on its client-side object)
    from paraview.modules.vtkRemotingCore import vtkProcessModule
    from paraview.simple import (GenerateGlobalIds, MGMFilter, MGMFlood, MGMMotionMap, MGMParticleReader, MGMTear,
                                 Tetrahedralize, UpdatePipeline, Wavelet)
    ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    n = max(2, round((args.cells / 5.0) ** (1.0 / 3.0)))
    pulled_block(args, n)
    mesh = GenerateGlobalIds(Input=Tetrahedralize(Input=Wavelet(WholeExtent=[0, n, 0, n, 0, n])))
    mesh.UpdatePipeline()
    particles = MGMParticleReader(FileName=args.motion)
    flood = MGMFlood(Input=mesh, Particles=particles, Metric="Geometric", MaximumNumberOfParticles=4)
    motion = MGMMotionMap(Input=MGMFilter(Input=flood, Particles=particles), Particles=particles,
                          Method="Weighted Mean")
    tear = MGMTear(Input=motion, Particles=particles, ElongationThreshold=1.3)
    times = particles.TimestepValues
    UpdatePipeline(time=times[0], proxy=motion)  # (the flood and the filter once, before)
    before_tear = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    local = tear.GetClientSideObject()
    steps = []
    for t in times:
        start = time.perf_counter()
        UpdatePipeline(time=t, proxy=tear)
        seconds = time.perf_counter() - start
        events = local.GetOutputDataObject(0).GetFieldData().GetArray("MGM_TearEvents")
        steps.append((seconds, local.GetBytesExchanged(), events.GetNumberOfTuples() if events else 0))
    torn = [s for s, before in zip(steps[1:], steps) if s[2] > before[2]]
    quiet = [s for s, before in zip(steps[1:], steps) if s[2] == before[2]]
    figures = {"ranks": ranks, "cells": mesh.GetDataInformation().GetNumberOfCells(), "first_s": steps[0][0],
               "torn_steps": len(torn), "tears": steps[-1][2],
               "torn_s": statistics.median([s[0] for s in torn]) if torn else 0.0,
               "torn_bytes": statistics.median([s[1] for s in torn]) if torn else 0,
               "torn_most": max([s[1] for s in torn]) if torn else 0,
               "quiet_s": statistics.median([s[0] for s in quiet]) if quiet else 0.0,
               "quiet_bytes": statistics.median([s[1] for s in quiet]) if quiet else 0,
               "points": tear.GetDataInformation().GetNumberOfPoints(),
               "peak_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, "before_mib": before_tear}
    print("MGM-SCALE " + json.dumps(figures), flush=True)


def tear_table(args, rows):
    print("%d tetrahedra, %d particles, a block of 18 pulled apart over %d frames, MGM Tear (elongation > 1.3); "
          "%d cores" % (rows[0][0]["cells"], args.particles, args.frames, os.cpu_count()))
    print("%5s  %7s  %11s  %8s  %23s  %10s  %14s  %5s  %9s  %27s" % (
        "ranks", "first s", "torn steps", "torn s", "torn: rank 0 MiB (most)", "quiet s", "quiet: rank 0 B", "tears",
        "points", "rank 0 peak MiB (untorn)"))
    for found in rows:
        r = found[0]
        print("%5d  %7.2f  %11d  %8.3f  %14.2f (%6.2f)  %10.3f  %14d  %5d  %9d  %18.0f (%5.0f)" % (
            r["ranks"], r["first_s"], r["torn_steps"], r["torn_s"], r["torn_bytes"] / 2.0 ** 20,
            r["torn_most"] / 2.0 ** 20, r["quiet_s"], r["quiet_bytes"], r["tears"], r["points"], r["peak_mib"],
            r["before_mib"]))


def worker(args):
    sys.path.insert(0, os.path.join(args.build, "lib", "python%d.%d" % sys.version_info[:2], "site-packages"))
    import mgm  # noqa: F401  (the flood's own getters on its client-side object)
    from paraview.modules.vtkRemotingCore import vtkProcessModule
    from paraview.simple import (GenerateGlobalIds, MGMFilter, MGMFlood, MGMMotionMap, MGMParticleReader, Tetrahedralize,
                                 UpdatePipeline, Wavelet)
    # pvbatch runs this script on the first rank; the proxies drive every rank
    ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    n = max(2, round((args.cells / 5.0) ** (1.0 / 3.0)))  # 5 tetrahedra per voxel
    if True:  # the motion: particles on a jittered lattice, swaying (every rank reads it)
        import random
        random.seed(2012)
        side = round(args.particles ** (1.0 / 3.0))
        rest = [tuple(n * (c + 0.5 + 0.3 * random.uniform(-1, 1)) / side for c in (i, j, k))  # in the box
                for i in range(side) for j in range(side) for k in range(side)]
        with open(args.motion, "w") as out:
            out.write("time,id,x,y,z\n")
            for f in range(args.frames):
                for p, (x, y, z) in enumerate(rest):
                    out.write("%g,%d,%.9g,%.9g,%.9g\n" % (0.04 * f, p, x + 0.002 * f * z, y, z))
    mesh = GenerateGlobalIds(Input=Tetrahedralize(Input=Wavelet(WholeExtent=[0, n, 0, n, 0, n])))
    mesh.UpdatePipeline()
    particles = MGMParticleReader(FileName=args.motion)
    flood = MGMFlood(Input=mesh, Particles=particles, Metric="Topological", MaximumNumberOfParticles=8,
                     **(dict(NodeDimension=3, ArcDimension=2) if args.volumes else {}))

    def timed(update):  # an update returns when every rank has done its part
        start = time.perf_counter()
        update()
        return time.perf_counter() - start

    first = timed(lambda: UpdatePipeline(proxy=flood))
    refloods = []
    for repeat in range(5):  # a new cut-off each time: the flood again, the graph kept
        flood.Cutoff = 1e9 + repeat
        refloods.append(timed(lambda: UpdatePipeline(proxy=flood)))
    local = flood.GetClientSideObject()
    vertex_flood = MGMFlood(Input=mesh, Particles=particles, Metric="Geometric", MaximumNumberOfParticles=8)
    selection = MGMFilter(Input=vertex_flood if args.volumes else flood, Particles=particles, Mode="Count", Count=4)
    motion = MGMMotionMap(Input=selection, Particles=particles, Method="Weighted Mean")
    times = particles.TimestepValues
    UpdatePipeline(time=times[0], proxy=motion)
    frames = timed(lambda: [UpdatePipeline(time=t, proxy=motion) for t in times[1:]]) / max(1, len(times) - 1)
    figures = {"ranks": ranks, "cells": mesh.GetDataInformation().GetNumberOfCells(),
               "flood_s": first, "reflood_s": statistics.median(refloods), "floods": local.GetNumberOfFloods(),
               "bytes": local.GetBytesExchanged(), "frame_ms": 1e3 * frames}
    print("MGM-SCALE " + json.dumps(figures), flush=True)


def driver(args):
    plugin = os.path.join(args.build, "lib", "paraview-plugins", "MGMPlugin")
    env = dict(os.environ, PV_PLUGIN_PATH=plugin)
    rows = []
    for ranks in args.ranks:
        command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "pvbatch", "--mpi",
                   os.path.abspath(__file__), "--worker", "--cells", str(args.cells), "--particles",
                   str(args.particles), "--frames", str(args.frames), "--motion", args.motion, "--build", args.build]
        command += ["--volumes"] if args.volumes else []
        command += ["--tear"] if args.tear else []
        out = subprocess.run(command, env=env, capture_output=True, text=True)
        found = [json.loads(line.split(" ", 1)[1]) for line in out.stdout.splitlines() if line.startswith("MGM-SCALE ")]
        if out.returncode != 0 or len(found) != 1:
            sys.exit("mpirun -np %d failed:\n%s%s" % (ranks, out.stdout[-3000:], out.stderr[-3000:]))
        rows.append(found)
    if args.tear:
        return tear_table(args, rows)
    print("%d tetrahedra, %d particles, K = 8 (flood of %s), K = 4 weighted mean over %d frames; %d cores" % (
        rows[0][0]["cells"], args.particles, "volumes" if args.volumes else "vertices", args.frames, os.cpu_count()))
    print("%5s  %9s  %10s  %6s  %18s  %9s" % ("ranks", "flood s", "re-flood s", "floods", "rank 0 received MiB",
                                             "frame ms"))
    for found in rows:
        r = found[0]
        print("%5d  %9.3f  %10.3f  %6d  %18.2f  %9.2f" % (r["ranks"], r["flood_s"], r["reflood_s"], r["floods"],
                                                          r["bytes"] / 2.0 ** 20, r["frame_ms"]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--cells", type=int, default=1000000)
    parser.add_argument("--particles", type=int, default=1000)
    parser.add_argument("--frames", type=int, default=None, help="100 (with --tear: 20)")
    parser.add_argument("--tear", action="store_true", help="tear a block pulled apart in the box")
    parser.add_argument("--volumes", action="store_true", help="flood the tetrahedra (arcs: faces), not the vertices")
    parser.add_argument("--motion", default=os.path.join("/tmp", "mgm-scale-motion.csv"))
    parser.add_argument("--build", default=os.path.abspath(os.path.join(HERE, "..", "..", "build")))
    args = parser.parse_args()
    args.frames = args.frames or (20 if args.tear else 100)
    if args.worker:
        tear_worker(args) if args.tear else worker(args)
    else:
        driver(args)


if __name__ == "__main__":
    main()
