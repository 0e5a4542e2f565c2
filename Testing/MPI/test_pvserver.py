# SPDX-License-Identifier: GPL-3.0-or-later
"""A ParaView client connected to `mpirun -np 2 pvserver` on the loopback address (from
CTest, under a virtual X server): the plugin loaded on both sides, the elephant spread
over the server's ranks and mapped by MGM Mapping (PKA05, no tear); the result fetched to
the client equals one process's (the same filter through `import mgm`, in the client).

    pvpython Testing/MPI/test_pvserver.py   (MGM_PLUGIN, MGM_SOURCE_DIR, MGM_BUILD_DIR set)
"""
import os
import socket
import subprocess
import sys
import time

from paraview.simple import (Connect, Disconnect, GenerateGlobalIds, LoadPlugin, RedistributeDataSet, UpdatePipeline,
                             XMLUnstructuredGridReader)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pv_testing import SOURCE, check, gather  # noqa: E402
from test_flood_pieces import BUILD, one_process_mapping  # noqa: E402

MESH, MOTION = os.path.join(BUILD, "Data", "elephant.vtu"), os.path.join(SOURCE, "Data", "elephant-motion.csv")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    port = free_port()
    # pvpython is an MPI process of its own (a singleton): its MPI variables would make the
    # server's mpirun think it is nested in it
    clean = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
    server = subprocess.Popen(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", "pvserver",
                               "--server-port=%d" % port], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              env=clean)
    try:
        said = []
        for line in server.stdout:  # pvserver says when it listens
            said.append(line)
            if "Accepting connection" in line:
                break
        else:
            check(False, "pvserver did not start: exit %s\n%s" % (server.wait(), "".join(said[-30:])))

        connection = None
        for _ in range(40):
            connection = Connect("localhost", port)
            if connection:
                break
            time.sleep(0.25)
        check(connection is not None, "the client did not connect to pvserver on port %d" % port)
        LoadPlugin(os.environ["MGM_PLUGIN"], remote=True, ns=globals())
        LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
        ranks = connection.GetNumberOfDataPartitions()
        check(ranks == 2, "pvserver runs %d ranks, not 2" % ranks)
        mesh = GenerateGlobalIds(Input=RedistributeDataSet(Input=XMLUnstructuredGridReader(FileName=[MESH])))
        particles = MGMParticleReader(FileName=MOTION)  # noqa: F821
        mapping = MGMMapping(Input=mesh, Particles=particles, Preset="PKA05", Tear=0)  # noqa: F821
        t = particles.TimestepValues[len(particles.TimestepValues) // 2]
        UpdatePipeline(time=t, proxy=mapping)
        rest, moved = gather(mesh), gather(mapping)
        check(moved.GetNumberOfPoints() == rest.GetNumberOfPoints() > 0, "the client got %d of %d points" % (
            moved.GetNumberOfPoints(), rest.GetNumberOfPoints()))
        gids = rest.GetPointData().GetArray("GlobalPointIds")
        rest_of = {int(gids.GetValue(i)): tuple(round(c, 9) for c in rest.GetPoint(i)) for i in range(rest.GetNumberOfPoints())}
        expected = one_process_mapping(MESH, MOTION, t)
        moved_gids = moved.GetPointData().GetArray("GlobalPointIds")
        worst = max(max(abs(a - b) for a, b in zip(moved.GetPoint(i), expected[rest_of[int(moved_gids.GetValue(i))]]))
                    for i in range(moved.GetNumberOfPoints()))
        check(worst <= 1e-12, "through pvserver a vertex is %g from one process's" % worst)
        Disconnect()
        print("pvserver, %d ranks: MGM Mapping from a connected client = one process (within %.1e)" % (ranks, worst))
    finally:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()


if __name__ == "__main__":
    main()
