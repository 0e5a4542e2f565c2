# SPDX-License-Identifier: GPL-3.0-or-later
"""Small helpers the Data/ scripts share: read CGAL's OFF surfaces, write .vtu files."""
import tarfile

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"  # Debian package libcgal-demo


def read_off(text):
    """A vtkPolyData from the text of an OFF file (triangles or polygons)."""
    tokens = [t for line in text.splitlines() for t in line.split("#", 1)[0].split()]
    if not tokens or tokens[0] != "OFF":
        raise ValueError("not an OFF file: it must start with 'OFF'")
    n_points, n_faces = int(tokens[1]), int(tokens[2])
    values = iter(tokens[4:])
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for _ in range(n_points):
        points.InsertNextPoint(float(next(values)), float(next(values)), float(next(values)))
    polys = vtkCellArray()
    for _ in range(n_faces):
        n = int(next(values))
        polys.InsertNextCell(n, [int(next(values)) for _ in range(n)])
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(polys)
    return surface


def read_cgal_surface(name, archive=CGAL_DATA):
    """CGAL's data/meshes/<name> from the archive Debian's libcgal-demo ships."""
    with tarfile.open(archive) as tar:
        return read_off(tar.extractfile("data/meshes/" + name).read().decode())


def write_vtu(grid, path):
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputData(grid)
    writer.SetFileName(str(path))
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    if not writer.Write():
        raise RuntimeError("could not write " + str(path))
