# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython: load MGMPlugin from the build tree and run the chain through its proxies.

    MGM_PLUGIN=build/lib/paraview-plugins/MGMPlugin/MGMPlugin.so MGM_SOURCE_DIR=. pvpython Testing/Plugin/test_plugin.py
"""
import math
import os
import tempfile

from paraview.simple import (ExtractSurface, GetAnimationScene, LoadPlugin, Sphere, UpdatePipeline,
                             XMLUnstructuredGridReader)
from paraview import servermanager
from pv_testing import SOURCE, check  # noqa: E402



def main():
    plugin = os.environ["MGM_PLUGIN"]
    LoadPlugin(plugin, remote=False, ns=globals())
    import mgm  # the Python package and the plugin share libMGMFilters.so: both in one session
    check(hasattr(mgm, "vtkMGMFlood"), "import mgm after LoadPlugin")

    # a rigid translation of 6 particles along the beam, 3 frames
    shifts = [(0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, 1.0, -0.25)]
    motion = os.path.join(tempfile.mkdtemp(), "motion.csv")
    with open(motion, "w") as out:
        out.write("time,id,x,y,z\n")
        for t, s in enumerate(shifts):
            for i in range(6):
                out.write("%d,%d,%r,%r,%r\n" % (t, 40 + i, 1.0 + 1.6 * i + s[0], s[1], s[2]))

    mesh = XMLUnstructuredGridReader(FileName=[os.path.join(SOURCE, "Data", "beam.vtu")])
    particles = MGMParticleReader(FileName=motion)  # noqa: F821 (defined by LoadPlugin)
    flood = MGMFlood(Input=mesh, Particles=particles, MaximumNumberOfParticles=3)  # noqa: F821
    selection = MGMFilter(Input=flood, Particles=particles, Mode="Nearest")  # noqa: F821
    motion_map = MGMMotionMap(Input=selection, Particles=particles, Method="Mean")  # noqa: F821
    check(list(motion_map.TimestepValues) == [0.0, 1.0, 2.0], "time steps %s" % list(motion_map.TimestepValues))

    rest = servermanager.Fetch(mesh)
    for t in (2.0, 1.0, 2.0):
        UpdatePipeline(time=t, proxy=motion_map)
        out = servermanager.Fetch(motion_map)
        ids = out.GetPointData().GetArray("MGM_ParticleIds")
        check(ids is not None and ids.GetRange() == (40.0, 45.0), "MGM_ParticleIds holds the ids 40-45")
        check(out.GetPointData().GetArray("MGM_Cluster") is not None, "MGM_Cluster")
        worst = 0.0
        for i in range(rest.GetNumberOfPoints()):
            a, b = rest.GetPoint(i), out.GetPoint(i)
            worst = max(worst, max(abs(b[c] - a[c] - shifts[int(t)][c]) for c in range(3)))
        check(worst < 1e-12, "time %g: the beam is not translated rigidly (error %g)" % (t, worst))

    # the geometrical mapping's other modes through the proxies' enumerations
    flood.Metric = "Topological"
    flood.RootMode = "Nearest Vertices"
    flood.NumberOfRoots = 2
    flood.WeightParticleId = 42
    selection.Mode = "At Least"
    selection.Count = 2
    selection.Interval = [0.0, 1.0]
    UpdatePipeline(time=0.0, proxy=selection)
    mapped = servermanager.Fetch(selection)
    weight = mapped.GetPointData().GetArray("MGM_ParticleWeight")
    check(weight is not None and weight.GetRange()[0] == 0.0, "MGM_ParticleWeight of particle 42")
    check(mapped.GetPointData().GetArray("MGM_ParticleIds").GetNumberOfComponents() == 3,
          "At Least keeps up to the flood's K components")

    # every motion mapping method moves the beam rigidly with the rigid particles
    for method in ("Weighted Mean", "RBF", "Shape Matching"):
        motion_map.Method = method
        if method == "RBF":
            motion_map.Kernel = "Thin Plate Spline"
        UpdatePipeline(time=2.0, proxy=motion_map)
        out = servermanager.Fetch(motion_map)
        worst = max(abs(out.GetPoint(i)[c] - rest.GetPoint(i)[c] - shifts[2][c])
                    for i in range(rest.GetNumberOfPoints()) for c in range(3))
        check(worst < 1e-9, "%s: the beam is not translated rigidly (error %g)" % (method, worst))
    check(motion_map.Kernel.GetXMLName() == "ThinPlateSpline", "the kernel proxy list")
    motion_map.Reference = "Previous"
    UpdatePipeline(time=2.0, proxy=motion_map)
    out = servermanager.Fetch(motion_map)
    check(abs(out.GetPoint(0)[1] - rest.GetPoint(0)[1] - shifts[2][1]) < 1e-9, "the previous-frame reference")

    # the animation scene sees the particles' times
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    check(math.isclose(scene.EndTime, 2.0), "animation end time %g" % scene.EndTime)

    # the built-in motion model, added with its defaults, moves (Pull Apart)
    default = MGMMassInteraction()  # noqa: F821
    UpdatePipeline(time=default.TimestepValues[-1], proxy=default)
    check(default.Scenario == "Pull Apart" and default.GetDataInformation().GetBounds()[0] < -1.0,
          "MGM Mass Interaction with its defaults does not move: %s" % (default.GetDataInformation().GetBounds(),))

    # the built-in motion model drives the same chain
    model = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=0.5)  # noqa: F821
    pulled = MGMMotionMap(Input=MGMFilter(Input=MGMFlood(Input=mesh, Particles=model), Particles=model),  # noqa: F821
                          Particles=model)
    end = model.TimestepValues[-1]
    UpdatePipeline(time=end, proxy=pulled)
    bounds = pulled.GetDataInformation().GetBounds()
    check(abs(bounds[0] + 1.5) < 1e-9 and abs(bounds[1] - 11.5) < 1e-9, "pull apart bounds %s" % (bounds,))
    UpdatePipeline(time=end, proxy=model)
    broken = servermanager.Fetch(model).GetFieldData().GetArray("BrokenLinks")
    check(broken is not None and broken.GetNumberOfTuples() > 0, "BrokenLinks of the pull apart")

    # the pulled beam tears in two where the model's links broke; scrubbing keeps the tears
    # (particles a vertex apart: each one's area spans several vertices)
    coarse = MGMMassInteraction(Scenario="Pull Apart", LatticeSpacing=1.0)  # noqa: F821
    moved = MGMMotionMap(Input=MGMFilter(Input=MGMFlood(Input=mesh, Particles=coarse), Particles=coarse),  # noqa: F821
                         Particles=coarse)
    tear = MGMTear(Input=moved, Particles=coarse, ParticleEvents=0)  # noqa: F821
    check(list(tear.TimestepValues) == list(coarse.TimestepValues), "MGM Tear follows the particles' times")
    fragments = []
    for t in (end, coarse.TimestepValues[len(coarse.TimestepValues) // 2], end):
        UpdatePipeline(time=t, proxy=tear)
        torn = servermanager.Fetch(tear)
        fragments.append(torn.GetCellData().GetArray("MGM_Fragment").GetRange()[1] + 1)
        check(torn.GetFieldData().GetArray("MGM_TearEvents") is not None, "MGM_TearEvents")
    check(fragments[0] == fragments[2] >= 2 and fragments[1] <= fragments[0],
          "the beam torn at the end, the same after scrubbing: %s" % fragments)
    UpdatePipeline(time=end, proxy=tear)
    check(tear.GetDataInformation(1).GetNumberOfCells() > 0, "the fragments' surfaces on output 1")
    check(tear.GetCellDataInformation().GetArray("MGM_Fragment") is not None, "MGM_Fragment in the GUI's data")

    # MGM Skin: the beam's own surface carried by the torn mesh, broken with it and capped
    skin = MGMSkin(Input=tear, Surface=ExtractSurface(Input=mesh))  # noqa: F821
    check(list(skin.TimestepValues) == list(coarse.TimestepValues), "MGM Skin follows the mesh's times")
    UpdatePipeline(time=end, proxy=skin)
    skinned = servermanager.Fetch(skin)
    check(skinned.GetNumberOfPoints() > mesh.GetDataInformation().GetNumberOfPoints() // 4 and
          skinned.GetPointData().GetArray("MGM_SkinBinding") is not None and
          skinned.GetCellData().GetArray("MGM_SkinMaterial").GetRange()[1] == 1,
          "MGM Skin: the torn beam's skin with its caps (MGM_SkinMaterial 1)")

    # a motion that fails at its third frame (a particle missing): the tear asked for a later
    # time returns with the motion map's error and an empty output (it used to spin)
    failing = os.path.join(tempfile.mkdtemp(), "failing.csv")
    with open(failing, "w") as out:
        out.write("time,id,x,y,z\n")
        for t in range(4):
            for i in range(6):
                if (t, i) != (2, 3):
                    out.write("%d,%d,%r,0,0\n" % (t, i, 1.0 + 1.6 * i + 0.1 * t))
    bad = MGMParticleReader(FileName=failing)  # noqa: F821
    bad_tear = MGMTear(Input=MGMMotionMap(Input=MGMFilter(Input=MGMFlood(Input=mesh, Particles=bad),  # noqa: F821
                                                          Particles=bad), Particles=bad), Particles=bad)
    check(bad_tear.GetClientSideObject().GetExecutive().GetClassName() == "vtkMGMExecutive",
          "the proxies use vtkMGMExecutive")
    UpdatePipeline(time=3.0, proxy=bad_tear)
    check(bad_tear.GetDataInformation().GetNumberOfPoints() == 0, "a failed step gives an empty output")
    UpdatePipeline(time=1.0, proxy=bad_tear)
    check(bad_tear.GetDataInformation().GetNumberOfPoints() > 0, "the steps before the failure still tear")

    inside = MGMMassInteractionInMesh(Input=mesh, LatticeSpacing=0.5)  # noqa: F821
    UpdatePipeline(time=0.5, proxy=inside)
    check(inside.GetDataInformation().GetNumberOfPoints() == 525, "the lattice inside the beam")
    check(inside.GetProperty("Bounds").GetPanelVisibility() == "never" and
          MGMMassInteraction().GetProperty("Bounds").GetPanelVisibility() == "default",  # noqa: F821
          "In Mesh shows Bounds, which it ignores (or the plain source hides them)")

    tetrahedralize = MGMTetrahedralize(Input=Sphere())  # noqa: F821
    UpdatePipeline(proxy=tetrahedralize)
    check(tetrahedralize.GetDataInformation().GetNumberOfCells() > 0, "MGM Tetrahedralize made no tetrahedra")
    print("test_plugin: MGM Flood -> Filter -> Motion Map -> Tear in pvpython: ok")


if __name__ == "__main__":
    main()
