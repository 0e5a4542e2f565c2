# SPDX-License-Identifier: GPL-3.0-or-later
"""Under MPI (mpirun -np N pvbatch --mpi, from CTest): the elephant (tetrahedra) and the beam
(hexahedra) distributed over the ranks (RedistributeDataSet, then Generate Global Ids), and
the topological and hybrid floods of every root mode over the pieces: each node's K best
(particle, weight) pairs, gathered, equal those of one process on the whole mesh (the same
flood through `import mgm`, in this process): the ids exactly, the weights to 1e-12. Then
chains of flood, filter (Inside Volume, Count, At Least) and motion map (weighted mean,
global RBF, shape matching, mean): the association and the cluster ids equal, every vertex
moved where one process moves it; and MGM Mapping (PKA05, no tear) likewise. The floods and
the chains again with a layer of ghost cells (GhostCellsGenerator): every copy of a node
equals one process's node. A split mesh without global ids is numbered by the flood: the
same flood, the ids passed on; one that gives a global id to two points of a piece at
different positions gets an error that says so, on every rank, no rank left waiting.

    mpirun -np 2 pvbatch --mpi Testing/MPI/test_flood_pieces.py   (MGM_PLUGIN, MGM_SOURCE_DIR, MGM_BUILD_DIR set)
"""
import itertools
import os
import sys

from paraview.simple import (GenerateGlobalIds, GhostCellsGenerator, LoadPlugin, ProgrammableFilter, RedistributeDataSet,
                             UpdatePipeline, XMLUnstructuredGridReader)
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from pv_testing import SOURCE, check, gather, mpi_ranks  # noqa: E402

BUILD = os.environ.get("MGM_BUILD_DIR", os.path.join(SOURCE, "build"))
MESHES = {"elephant": (os.path.join(BUILD, "Data", "elephant.vtu"), os.path.join(SOURCE, "Data", "elephant-motion.csv")),
          "beam": (os.path.join(SOURCE, "Data", "beam.vtu"), os.path.join(SOURCE, "Data", "beam-motion.csv"))}
# (label, flood settings): the metrics and root modes that flood over the graph
FLOODS = [("topological, nearest vertex", dict(Metric="Topological")),
          ("topological, 4 nearest vertices", dict(Metric="Topological", RootMode="Nearest Vertices", NumberOfRoots=4)),
          ("topological, enclosing cell", dict(Metric="Topological", RootMode="Enclosing Cell")),
          ("hybrid, K = 3", dict(Metric="Hybrid", MaximumNumberOfParticles=3)),
          ("topological, volumes through faces", dict(Metric="Topological", NodeDimension=3, ArcDimension=2))]
# (label, flood, filter, motion map settings): the chains through the stages over pieces
CHAINS = [("inside volume, weighted mean", dict(Metric="Topological"), dict(Mode="Inside Volume"),
           dict(Method="Weighted Mean")),
          ("4 nearest, global RBF", dict(Metric="Topological"), dict(Mode="Count", Count=4), dict(Method="RBF")),
          ("at least 4, shape matching clusters", dict(Metric="Hybrid"), dict(Mode="At Least", Count=4, Interval=[0, 0.05]),
           dict(Method="Shape Matching")),
          ("volumes inside volume", dict(Metric="Topological", NodeDimension=3, ArcDimension=2),
           dict(Mode="Inside Volume", Unreached="Nearest Particle"), None)]  # the motion map moves vertices only


def configure(algorithm, settings):
    """The pvpython settings on a VTK stage: "Inside Volume" -> SetModeToInsideVolume()."""
    for name, value in settings.items():
        if isinstance(value, str):
            getattr(algorithm, "Set%sTo%s" % (name, value.replace(" ", "")))()
        elif isinstance(value, list):
            getattr(algorithm, "Set" + name)(*value)
        else:
            getattr(algorithm, "Set" + name)(value)


def one_process_flood(mesh_file, motion_file, settings):
    import mgm
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(mesh_file)
    particles = mgm.vtkMGMParticleReader()
    particles.SetFileName(motion_file)
    flood = mgm.vtkMGMFlood()
    flood.SetInputConnection(mesh.GetOutputPort())
    flood.SetSourceConnection(particles.GetOutputPort())
    configure(flood, settings)
    flood.Update()
    return flood.GetOutput()


def one_process_chain(mesh_file, motion_file, settings, t):
    """(the filter's output, the motion map's output at t) of the chain on one process."""
    import mgm
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(mesh_file)
    particles = mgm.vtkMGMParticleReader()
    particles.SetFileName(motion_file)
    stages = [mgm.vtkMGMFlood(), mgm.vtkMGMFilter(), mgm.vtkMGMMotionMap()][:3 if settings[2] else 2]
    stages[0].SetInputConnection(mesh.GetOutputPort())
    for previous, stage, own in zip([None] + stages, stages, settings):
        if previous:
            stage.SetInputConnection(previous.GetOutputPort())
        stage.SetSourceConnection(particles.GetOutputPort())
        configure(stage, own)
    check(stages[-1].UpdateTimeStep(t), "the one-process chain failed")
    return stages[1].GetOutput(), stages[-1].GetOutput() if settings[2] else None, mesh.GetOutput()


def compare_chain(label, selection, moved, rest_of, expected, cells):
    """The filter's arrays (by node position) and the moved points (by rest position)."""
    names = ["MGM_ParticleIds", "MGM_Weights", "MGM_Cluster"]
    chosen, expected_filter, expected_motion, expected_rest = by_position(selection, names, cells), *expected
    want = by_position(expected_filter, names, cells)
    check(set(chosen) == set(want), "%s: the gathered nodes are not the mesh's" % label)
    for key, copies in chosen.items():
        for copy in copies:
            check(copy[0] == want[key][0][0] and copy[2] == want[key][0][2],
                  "%s: node at %s keeps %s in cluster %s, one process %s in %s" % (
                      label, key, copy[0], copy[2], want[key][0][0], want[key][0][2]))
            check(max(abs(a - b) for a, b in zip(copy[1], want[key][0][1])) <= 1e-12, "%s: weights differ" % label)
    if moved is None:
        return 0.0
    target = {tuple(round(c, 9) for c in expected_rest.GetPoint(i)): expected_motion.GetPoint(i)
              for i in range(expected_rest.GetNumberOfPoints())}
    gids = moved.GetPointData().GetArray("GlobalPointIds")
    worst = 0.0
    for i in range(moved.GetNumberOfPoints()):
        worst = max([worst] + [abs(a - b) for a, b in zip(moved.GetPoint(i), target[rest_of[int(gids.GetValue(i))]])])
    check(worst <= 1e-12, "%s: a vertex %g from one process's" % (label, worst))
    return worst


def one_process_mapping(mesh_file, motion_file, t):
    """{rounded rest position: moved position} of MGM Mapping (PKA05, no tear) on one process."""
    import mgm
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = vtkXMLUnstructuredGridReader()
    mesh.SetFileName(mesh_file)
    mesh.Update()
    particles = mgm.vtkMGMParticleReader()
    particles.SetFileName(motion_file)
    mapping = mgm.vtkMGMMapping()
    mapping.SetInputConnection(mesh.GetOutputPort())
    mapping.SetSourceConnection(particles.GetOutputPort())
    mapping.SetPreset("PKA05")
    mapping.SetTear(0)
    check(mapping.UpdateTimeStep(t), "the one-process MGM Mapping failed")
    rest, moved = mesh.GetOutput(), mapping.GetOutput()
    return {tuple(round(c, 9) for c in rest.GetPoint(i)): moved.GetPoint(i) for i in range(rest.GetNumberOfPoints())}


def ghosted(mesh):
    """`mesh` with a layer of ghost cells around each piece (checked: there are some); on 3
    ranks ParaView 5.11's generator copies some ghost points twice into one piece."""
    ghosts = GhostCellsGenerator(Input=mesh, BuildIfRequired=0, MinimumNumberOfGhosts=1)
    levels = gather(ghosts).GetCellData().GetArray("vtkGhostType")
    check(mpi_ranks() == 1 or (levels is not None and max(levels.GetRange()) > 0), "GhostCellsGenerator made no ghost cell")
    return ghosts


def by_position(data, array_names, cells=False):
    """{rounded position (of a point, or a cell's first point): [tuples of the arrays]}"""
    table = {}
    attributes = data.GetCellData() if cells else data.GetPointData()
    arrays = [attributes.GetArray(name) for name in array_names]
    check(all(a is not None for a in arrays), "arrays %s missing" % array_names)
    count = data.GetNumberOfCells() if cells else data.GetNumberOfPoints()
    for i in range(count):
        if cells:
            ids = data.GetCell(i).GetPointIds()
            key = tuple(sorted(tuple(round(c, 9) for c in data.GetPoint(ids.GetId(j))) for j in range(ids.GetNumberOfIds())))
        else:
            key = tuple(round(c, 9) for c in data.GetPoint(i))
        table.setdefault(key, []).append([a.GetTuple(i) for a in arrays])
    return table


def compare_floods(label, gathered, expected, cells):
    names = ["MGM_FloodIds", "MGM_FloodWeights"]
    got, want = by_position(gathered, names, cells), by_position(expected, names, cells)
    check(set(got) == set(want), "%s: the gathered nodes are not the mesh's (%d, %d)" % (label, len(got), len(want)))
    worst = 0.0
    for key, copies in got.items():
        ids, weights = want[key][0]
        for copy_ids, copy_weights in copies:
            check(copy_ids == ids, "%s: node at %s has particles %s (weights %s), one process %s (%s)" % (
                label, key, copy_ids, copy_weights, ids, weights))
            worst = max([worst] + [abs(a - b) for a, b in zip(copy_weights, weights)])
    check(worst <= 1e-12, "%s: weights differ from one process by %g" % (label, worst))
    return worst


def main():
    LoadPlugin(os.environ["MGM_PLUGIN"], remote=False, ns=globals())
    ranks = mpi_ranks()
    for name, (mesh_file, motion_file) in MESHES.items():
        reader = XMLUnstructuredGridReader(FileName=[mesh_file])
        spread = RedistributeDataSet(Input=reader)
        numbered = GenerateGlobalIds(Input=spread)
        particles = MGMParticleReader(FileName=motion_file)  # noqa: F821
        for ghosts, mesh in ((False, numbered), (True, ghosted(numbered))):
            for label, settings in FLOODS:
                label = label + (", ghost cells" if ghosts else "")
                flood = MGMFlood(Input=mesh, Particles=particles, **settings)  # noqa: F821
                UpdatePipeline(proxy=flood)
                worst = compare_floods("%s, %s" % (name, label), gather(flood),
                                       one_process_flood(mesh_file, motion_file, settings),
                                       settings.get("NodeDimension") == 3)
                print("%s, %s: %d ranks = one process (weights within %.1e)" % (name, label, ranks, worst))
                if label == FLOODS[0][0]:  # again on the same mesh: the shared vertices kept
                    flood.MaximumNumberOfParticles = 5
                    UpdatePipeline(proxy=flood)
                    compare_floods("%s, %s, K = 5 after K = 8" % (name, label), gather(flood),
                                   one_process_flood(mesh_file, motion_file, dict(settings, MaximumNumberOfParticles=5)),
                                   False)

    # flood -> filter -> motion map over pieces: the association, the clusters and the motion
    mesh_file, motion_file = MESHES["elephant"]
    particles = MGMParticleReader(FileName=motion_file)  # noqa: F821
    numbered = GenerateGlobalIds(Input=RedistributeDataSet(Input=XMLUnstructuredGridReader(FileName=[mesh_file])))
    rest = gather(numbered)
    gids = rest.GetPointData().GetArray("GlobalPointIds")
    rest_of = {int(gids.GetValue(i)): tuple(round(c, 9) for c in rest.GetPoint(i)) for i in range(rest.GetNumberOfPoints())}
    t = particles.TimestepValues[len(particles.TimestepValues) // 2]
    for (label, flood_settings, filter_settings, motion_settings), ghosts in itertools.product(CHAINS, (False, True)):
        mesh = ghosted(numbered) if ghosts else numbered
        label = label + (", ghost cells" if ghosts else "")
        flood = MGMFlood(Input=mesh, Particles=particles, **flood_settings)  # noqa: F821
        selection = MGMFilter(Input=flood, Particles=particles, **filter_settings)  # noqa: F821
        motion = MGMMotionMap(Input=selection, Particles=particles, **motion_settings) if motion_settings else None  # noqa: F821
        UpdatePipeline(time=t, proxy=motion or selection)
        worst = compare_chain("elephant, " + label, gather(selection), gather(motion) if motion else None, rest_of,
                              one_process_chain(mesh_file, motion_file, (flood_settings, filter_settings, motion_settings), t),
                              flood_settings.get("NodeDimension") == 3)
        print("elephant, %s at t = %g: %d ranks = one process (within %.1e)" % (label, t, ranks, worst))

    # MGM Mapping (PKA05: topological flood, shape matching), no tear: every vertex where one
    # process puts it (the pieces' points found by their global ids' rest positions)
    mapping = MGMMapping(Input=numbered, Particles=particles, Preset="PKA05", Tear=0)  # noqa: F821
    UpdatePipeline(time=t, proxy=mapping)
    moved = gather(mapping)
    expected = one_process_mapping(mesh_file, motion_file, t)
    check(moved.GetNumberOfPoints() == rest.GetNumberOfPoints(), "MGM Mapping over the pieces lost points")
    moved_gids = moved.GetPointData().GetArray("GlobalPointIds")
    worst = 0.0
    for i in range(moved.GetNumberOfPoints()):
        want = expected[rest_of[int(moved_gids.GetValue(i))]]
        worst = max([worst] + [abs(a - b) for a, b in zip(moved.GetPoint(i), want)])
    check(worst <= 1e-12, "MGM Mapping over the pieces: a vertex %g from one process's" % worst)
    print("elephant, MGM Mapping PKA05 at t = %g: %d ranks = one process (within %.1e)" % (t, ranks, worst))

    # a split mesh without global point ids: the flood numbers it (Generate Global Ids), the
    # same flood as one process's, and passes the ids on
    unnumbered = RedistributeDataSet(Input=XMLUnstructuredGridReader(FileName=[mesh_file]))
    bare = MGMFlood(Input=unnumbered, Particles=particles, Metric="Topological")  # noqa: F821
    UpdatePipeline(proxy=bare)
    flooded = gather(bare)
    compare_floods("elephant, no global ids", flooded, one_process_flood(mesh_file, motion_file, dict(Metric="Topological")),
                   False)
    check(ranks == 1 or (flooded.GetPointData().GetGlobalIds() is not None and
                         flooded.GetCellData().GetGlobalIds() is not None),
          "the flood of a mesh split without global ids does not pass on the ids it generated")
    print("elephant, no global ids: numbered by the flood, %d ranks = one process" % ranks)
    # the geometric flood numbers it too, so that Inside Volume (and the tear) can join the pieces
    settings = (dict(Metric="Geometric"), dict(Mode="Inside Volume"), dict(Method="Weighted Mean"))
    geometric = MGMFlood(Input=unnumbered, Particles=particles, **settings[0])  # noqa: F821
    selection = MGMFilter(Input=geometric, Particles=particles, **settings[1])  # noqa: F821
    motion = MGMMotionMap(Input=selection, Particles=particles, **settings[2])  # noqa: F821
    UpdatePipeline(time=t, proxy=motion)
    flooded = gather(geometric)
    gids = flooded.GetPointData().GetGlobalIds()
    check(ranks == 1 or gids is not None, "the geometric flood of a mesh split without ids passes on no ids")
    if gids is not None:
        rest_of = {int(gids.GetValue(i)): tuple(round(c, 9) for c in flooded.GetPoint(i))
                   for i in range(flooded.GetNumberOfPoints())}
        worst = compare_chain("elephant, no global ids, geometric, inside volume", gather(selection), gather(motion),
                              rest_of, one_process_chain(mesh_file, motion_file, settings, t), False)
        print("elephant, no global ids, geometric flood, inside volume, weighted mean at t = %g: "
              "%d ranks = one process (within %.1e)" % (t, ranks, worst))
    if ranks > 1:  # on one rank nothing is split: no ids needed
        # a global point id given to two points of one piece at different positions
        console = vtkOutputWindow.GetInstance()
        messages = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(messages)
        clash = ProgrammableFilter(Input=numbered, CopyArrays=1, Script=(
            "ids = self.GetOutput().GetPointData().GetGlobalIds()\n"
            "if ids.GetNumberOfTuples() > 1: ids.SetValue(1, ids.GetValue(0))"))
        UpdatePipeline(proxy=MGMFlood(Input=clash, Particles=particles, Metric="Topological"))  # noqa: F821
        vtkOutputWindow.SetInstance(console)
        check("is given to two points of one piece" in messages.GetOutput() and "different positions" in messages.GetOutput(),
              "no clear error for a global id given to two points:\n" + messages.GetOutput())
    print("MPI, %d ranks: the floods over the pieces = one process" % ranks)


if __name__ == "__main__":
    main()
