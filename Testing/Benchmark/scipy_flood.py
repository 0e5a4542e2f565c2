# SPDX-License-Identifier: GPL-3.0-or-later
"""The peer of MGMBenchmarkFlood: the same unit-weight floods by scipy.sparse.csgraph.dijkstra
on the graph the benchmark dumped (compressed rows). Prints its median time and the largest
difference from MGM's K best weights.   python3 scipy_flood.py DIR K REPEATS"""
import sys
import time

import numpy
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

directory, k, repeats = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
offsets = numpy.fromfile(directory + "/offsets.i64", dtype=numpy.int64)
targets = numpy.fromfile(directory + "/targets.i64", dtype=numpy.int64)
roots = numpy.fromfile(directory + "/roots.i64", dtype=numpy.int64)
ours = numpy.fromfile(directory + "/ours.f64").reshape(-1, k)
n = offsets.size - 1
graph = csr_matrix((numpy.ones(targets.size), targets, offsets), shape=(n, n))
times = []
for _ in range(repeats):
    start = time.perf_counter()
    distances = dijkstra(graph, directed=True, indices=roots)
    times.append(time.perf_counter() - start)
best = numpy.sort(distances.T, axis=1)[:, :k]
print("scipy median %.6f s, max difference %g (scipy %s)" % (
    sorted(times)[len(times) // 2], numpy.abs(best - ours).max(), __import__("scipy").__version__))
