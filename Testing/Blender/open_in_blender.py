# SPDX-License-Identifier: GPL-3.0-or-later
"""Open a USD stage in Blender (bpy, Blender as a Python module, in the Blender venv) as an
animator would (File > Import > Universal Scene Description) and report what Blender sees:

    python open_in_blender.py stage.usdc report.npz FRAME [FRAME ...]

report.npz: the scene's frame range; for each frame asked, the evaluated mesh's vertex
positions, each face's colour (displayColor), its faces' corners (vertex indices, face after face) and their UVs (NaN without), and its loose
parts (connected components of its edges), with the UV layers' names. Run by
Testing/Python/test_usd.py, which compares it with MGM's own frames.
"""
import sys

import bpy
import numpy


def loose_parts(mesh):
    """The number of connected components of the mesh's vertices through its edges."""
    parent = numpy.arange(len(mesh.vertices))
    edges = numpy.zeros(2 * len(mesh.edges), dtype=numpy.int64)
    mesh.edges.foreach_get("vertices", edges)

    def root(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b in edges.reshape(-1, 2):
        ra, rb = root(a), root(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    return len({root(v) for v in range(len(mesh.vertices))})


def main(stage, report, frames):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.wm.usd_import(filepath=stage, set_frame_range=True, import_materials=True)
    if result != {"FINISHED"}:
        raise SystemExit("Blender did not import %s: %s" % (stage, result))
    scene = bpy.context.scene
    meshes = [o for o in scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        raise SystemExit("expected one mesh object, Blender made %d" % len(meshes))
    obj = meshes[0]
    out = {"frame_range": numpy.array([scene.frame_start, scene.frame_end]),
           "materials": numpy.array([s.material.name if s.material else "" for s in obj.material_slots])}
    for frame in frames:
        scene.frame_set(frame)
        evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
        mesh = evaluated.to_mesh()
        points = numpy.zeros(3 * len(mesh.vertices))
        mesh.vertices.foreach_get("co", points)
        corners = numpy.zeros(len(mesh.loops), dtype=numpy.int64)
        mesh.loops.foreach_get("vertex_index", corners)
        uvs = numpy.full((len(mesh.loops), 2), numpy.nan)
        if mesh.uv_layers:
            layer = numpy.zeros(2 * len(mesh.loops))
            mesh.uv_layers[0].data.foreach_get("uv", layer)
            uvs = layer.reshape(-1, 2)
        out["corners_%d" % frame] = corners
        # each face's colour (displayColor, by corner in Blender): its first corner's
        colours = numpy.full((len(mesh.polygons), 3), numpy.nan)
        if "displayColor" in mesh.attributes:
            attribute = mesh.attributes["displayColor"]
            values = numpy.zeros(4 * len(attribute.data))
            attribute.data.foreach_get("color", values)
            starts = numpy.zeros(len(mesh.polygons), dtype=numpy.int64)
            mesh.polygons.foreach_get("loop_start", starts)
            values = values.reshape(-1, 4)[:, :3]
            colours = values[starts] if attribute.domain == "CORNER" else values
        out["face_colours_%d" % frame] = colours
        out["points_%d" % frame] = points.reshape(-1, 3)
        out["uvs_%d" % frame] = uvs
        out["uv_layers_%d" % frame] = numpy.array([layer.name for layer in mesh.uv_layers])
        out["parts_%d" % frame] = numpy.array(loose_parts(mesh))
        out["faces_%d" % frame] = numpy.array(len(mesh.polygons))
        evaluated.to_mesh_clear()
    numpy.savez(report, **out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], [int(f) for f in sys.argv[3:]])
