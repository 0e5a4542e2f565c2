# SPDX-License-Identifier: GPL-3.0-or-later
"""mgm-usd: an MGM animation (a .pvd series) as a USD stage for Blender, Houdini, Maya.

    mgm-usd out/beam-skin.pvd -o out/beam-skin.usdc [--fps 24] [--up-axis Y]

One UsdGeomMesh, /MGM/<name>, time-sampled frame by frame (time code 1 is the first
frame): points, faces (their counts and indices, sampled again only when a tear changes
them), normals and texture coordinates (primvars:st) where the frames have them. A skin's
cap faces (MGM_SkinMaterial = 1) and, for a mesh series, the fragments' crack faces (a
face of a fragment's surface that is no face of the untorn mesh's surface) form the
GeomSubset "crack" with its own material; the rest form "skin"; displayColor (by face)
gives each its colour, which Blender reads every frame (a subset's material only at
import). Frames of unstructured
grids are taken by their outer surfaces, so every fragment is a closed surface.

Runs in the render venv (the `vtk` wheel and the pinned `usd-core`, scripts/setup.sh),
like mgm_render.py; in MGM's own Python, `mgm.write_usd(algorithm, path)` or
`python3 -m mgm.usd series.pvd out.usdc` run it.
"""
import argparse
import os
import sys

import numpy
from pxr import Gf, Sdf, Usd, UsdGeom, UsdShade, Vt
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mgm_render import UsageError, frame_files, frame_times, read  # noqa: E402

COLOURS = {"skin": (0.80, 0.78, 0.72), "crack": (0.90, 0.45, 0.12)}


def faces_of(surface):
    """The polygons of a vtkPolyData as (counts, indices) numpy arrays (strips as triangles)."""
    if surface.GetNumberOfStrips():
        triangles = vtkTriangleFilter()
        triangles.SetInputData(surface)
        triangles.Update()
        surface = triangles.GetOutput()
    polys = surface.GetPolys()
    offsets = numpy_support.vtk_to_numpy(polys.GetOffsetsArray()).astype(numpy.int64)
    indices = numpy_support.vtk_to_numpy(polys.GetConnectivityArray()).astype(numpy.int32)
    return numpy.diff(offsets).astype(numpy.int32), indices, surface


def face_keys(counts, indices, source):
    """Each face as the sorted tuple of the source points (MGM_SourcePointId) of its corners."""
    starts = numpy.concatenate(([0], numpy.cumsum(counts)))
    ids = source[indices]
    return [tuple(sorted(ids[starts[f]:starts[f + 1]])) for f in range(len(counts))]


class Frame:
    """A frame as USD wants it: points, faces, normals and UVs (or None), crack faces."""

    def __init__(self, data, uncut_faces, by_corner=False):
        if data.IsA("vtkPolyData"):
            surface = data
        else:
            extract = vtkDataSetSurfaceFilter()
            extract.SetInputData(data)
            extract.Update()
            surface = extract.GetOutput()
        self.counts, self.indices, surface = faces_of(surface)
        if len(self.counts) == 0:
            raise UsageError("a frame has no polygons to write (%d points)" % data.GetNumberOfPoints())
        self.points = numpy_support.vtk_to_numpy(surface.GetPoints().GetData()).astype(numpy.float32)
        pd = surface.GetPointData()
        normals, uvs = pd.GetNormals(), pd.GetTCoords()
        self.normals = numpy_support.vtk_to_numpy(normals).astype(numpy.float32) if normals else None
        self.uvs = (numpy_support.vtk_to_numpy(uvs)[:, :2].astype(numpy.float32)
                    if uvs is not None and uvs.GetNumberOfComponents() >= 2 else None)
        self.weld(pd.GetArray("MGM_SkinPointId"))
        if by_corner and self.interpolation == UsdGeom.Tokens.vertex:
            self.uvs = self.uvs[self.indices] if self.uvs is not None else None
            self.normals = self.normals[self.indices] if self.normals is not None else None
            self.interpolation = UsdGeom.Tokens.faceVarying
        material = surface.GetCellData().GetArray("MGM_SkinMaterial")
        source = pd.GetArray("MGM_SourcePointId")
        if material is not None:
            crack = numpy_support.vtk_to_numpy(material) == 1
        elif source is not None and uncut_faces is not None:
            keys = face_keys(self.counts, self.indices, numpy_support.vtk_to_numpy(source))
            crack = numpy.array([k not in uncut_faces for k in keys], dtype=bool)
        else:
            crack = numpy.zeros(len(self.counts), dtype=bool)
        self.crack = numpy.flatnonzero(crack).astype(numpy.int32)
        self.colours = numpy.where(crack[:, None], numpy.float32(COLOURS["crack"]),
                                   numpy.float32(COLOURS["skin"])).astype(numpy.float32)
        self.skin = numpy.flatnonzero(~crack).astype(numpy.int32)
        self.source = source

    def weld(self, stands_for):
        """A skin's caps copy their rims' points (in VTK, a point has one UV and one normal):
        in USD they share them, their UVs and normals by face corner, so that each fragment is
        one connected surface."""
        if stands_for is None:
            return
        self.interpolation = UsdGeom.Tokens.vertex
        if not welds(stands_for):
            return
        of = numpy_support.vtk_to_numpy(stands_for).astype(numpy.int64)
        keep = of == numpy.arange(len(of))
        corners = self.indices
        self.indices = (numpy.cumsum(keep) - 1)[of[corners]].astype(numpy.int32)
        self.points = self.points[keep]
        self.uvs = self.uvs[corners] if self.uvs is not None else None
        self.normals = self.normals[corners] if self.normals is not None else None
        self.interpolation = UsdGeom.Tokens.faceVarying

    def uncut_faces(self):
        """The faces of this (untorn) frame by source points: what later frames' faces are not
        when they are crack faces."""
        if self.source is None:
            return None
        return set(face_keys(self.counts, self.indices, numpy_support.vtk_to_numpy(self.source)))


def welds(stands_for):
    """True when MGM_SkinPointId names points that stand for others (a skin's caps)."""
    if stands_for is None:
        return False
    of = numpy_support.vtk_to_numpy(stands_for)
    return not numpy.array_equal(of, numpy.arange(len(of)))


def material(stage, name):
    """A UsdPreviewSurface material, /MGM/Materials/<name>, coloured by the faces'
    displayColor (its own colour where there is none). Blender assigns a subset's material
    once, at import; the colours it reads every frame, so the caps show in theirs."""
    result = UsdShade.Material.Define(stage, "/MGM/Materials/" + name)
    shader = UsdShade.Shader.Define(stage, "/MGM/Materials/%s/Surface" % name)
    shader.CreateIdAttr("UsdPreviewSurface")
    reader = UsdShade.Shader.Define(stage, "/MGM/Materials/%s/FaceColour" % name)
    reader.CreateIdAttr("UsdPrimvarReader_float3")
    reader.CreateInput("varname", Sdf.ValueTypeNames.Token).Set("displayColor")
    reader.CreateInput("fallback", Sdf.ValueTypeNames.Float3).Set(Gf.Vec3f(*COLOURS[name]))
    colour = reader.CreateOutput("result", Sdf.ValueTypeNames.Float3)
    shader.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).ConnectToSource(colour)
    shader.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(0.6)
    result.CreateSurfaceOutput().ConnectToSource(shader.ConnectableAPI(), "surface")
    return result


def uv_primvar(primvars, interpolation):
    """primvars:st, by vertex or by face corner (its interpolation is not time-sampled: a
    skin that gets caps is by face corner from then on, each sample the right size)."""
    primvar = primvars.CreatePrimvar("st", Sdf.ValueTypeNames.TexCoord2fArray, interpolation)
    primvar.SetInterpolation(interpolation)
    return primvar


def changed(previous, now):
    return previous is None or now is None or previous.shape != now.shape or not numpy.array_equal(previous, now)


def write_stage(series, output, fps=24.0, up_axis="Y", name=None):
    """Write the frames of `series` (a .pvd, or one .vtp/.vtu) as a USD stage at `output`."""
    files, times = frame_files(series), frame_times(series)
    name = prim_name(name or os.path.splitext(os.path.basename(series))[0])
    stage = Usd.Stage.CreateNew(output)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y if up_axis.upper() == "Y" else UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.SetTimeCodesPerSecond(fps)
    stage.SetFramesPerSecond(fps)
    stage.SetStartTimeCode(1)
    stage.SetEndTimeCode(len(files))
    root = UsdGeom.Xform.Define(stage, "/MGM")
    stage.SetDefaultPrim(root.GetPrim())
    stage.GetRootLayer().customLayerData = {"mgm:times": Vt.DoubleArray([t or 0.0 for t in times]),
                                            "mgm:series": os.path.basename(series)}
    mesh = UsdGeom.Mesh.Define(stage, "/MGM/" + name)
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    mesh.CreateOrientationAttr(UsdGeom.Tokens.rightHanded)
    subsets = {}
    for part in ("skin", "crack"):
        subset = UsdGeom.Subset.CreateGeomSubset(mesh, part, UsdGeom.Tokens.face, Vt.IntArray(),
                                                 UsdShade.Tokens.materialBind, UsdGeom.Tokens.partition)
        UsdShade.MaterialBindingAPI.Apply(subset.GetPrim()).Bind(material(stage, part))
        subsets[part] = subset
    primvars = UsdGeom.PrimvarsAPI(mesh)
    # UVs and normals by face corner in every frame when the last (the most torn) has caps
    # (an interpolation is not time-sampled)
    by_corner = welds(read(files[-1]).GetPointData().GetArray("MGM_SkinPointId"))
    last, uncut = {}, None
    for index, path in enumerate(files):
        code = Usd.TimeCode(index + 1)
        frame = Frame(read(path), uncut, by_corner)
        if index == 0:
            uncut = frame.uncut_faces()
        mesh.GetPointsAttr().Set(Vt.Vec3fArray.FromNumpy(frame.points), code)
        lo, hi = frame.points.min(axis=0), frame.points.max(axis=0)
        mesh.GetExtentAttr().Set(Vt.Vec3fArray([Gf.Vec3f(*map(float, lo)), Gf.Vec3f(*map(float, hi))]), code)
        # what a tear changes: written again only when it changes (USD holds a sample until the next)
        for key, value, write in (
                ("counts", frame.counts, lambda v: mesh.GetFaceVertexCountsAttr().Set(Vt.IntArray.FromNumpy(v), code)),
                ("indices", frame.indices, lambda v: mesh.GetFaceVertexIndicesAttr().Set(Vt.IntArray.FromNumpy(v), code)),
                ("crack", frame.crack, lambda v: subsets["crack"].GetIndicesAttr().Set(Vt.IntArray.FromNumpy(v), code)),
                ("colours", frame.colours, lambda v: mesh.CreateDisplayColorPrimvar(UsdGeom.Tokens.uniform).Set(
                    Vt.Vec3fArray.FromNumpy(v), code)),
                ("skin", frame.skin, lambda v: subsets["skin"].GetIndicesAttr().Set(Vt.IntArray.FromNumpy(v), code)),
                ("uvs", frame.uvs, lambda v: uv_primvar(primvars, frame.interpolation).Set(Vt.Vec2fArray.FromNumpy(v), code))):
            if value is not None and changed(last.get(key), value):
                write(value)
                last[key] = value
        if frame.normals is not None:
            mesh.CreateNormalsAttr().Set(Vt.Vec3fArray.FromNumpy(frame.normals), code)
            mesh.SetNormalsInterpolation(frame.interpolation)
    stage.GetRootLayer().Save()
    return len(files)


def prim_name(text):
    """A valid prim name from a file stem."""
    from pxr import Tf
    return Tf.MakeValidIdentifier(text) or "Mesh"


def main(argv=None):
    parser = argparse.ArgumentParser(prog="mgm-usd", description=__doc__.split("\n\n")[0])
    parser.add_argument("series", help="a .pvd series (or one .vtp/.vtu file) written by MGM")
    parser.add_argument("-o", "--output", required=True, help="the stage: .usdc, .usda or .usd")
    parser.add_argument("--fps", type=float, default=24.0, help="frames per second (default 24)")
    parser.add_argument("--up-axis", choices=["Y", "Z"], default="Y", help="the stage's up axis (default Y)")
    parser.add_argument("--name", help="the mesh prim's name (default: the series' file stem)")
    args = parser.parse_args(argv)
    if not args.output.endswith((".usd", ".usda", ".usdc")):
        parser.error("the output must end in .usd, .usda or .usdc: " + args.output)
    try:
        frames = write_stage(args.series, args.output, args.fps, args.up_axis, args.name)
    except UsageError as error:
        print("mgm-usd: " + str(error), file=sys.stderr)
        return 2
    print("mgm-usd: %d frames -> %s" % (frames, args.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
