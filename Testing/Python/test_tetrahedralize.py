# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkMGMTetrahedralize: the tetrahedra fill exactly the volume the surface encloses."""
import numpy
import pytest
from mgm_testing import Errors, read_mesh
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter, vtkMeshQuality
from vtkmodules.vtkCommonDataModel import VTK_TETRA

import mgm
from mgm_data import read_cgal_surface


def enclosed_volume(surface):
    """Divergence theorem over the triangles: an independent volume of a closed surface."""
    triangles = vtkTriangleFilter()
    triangles.SetInputData(surface)
    triangles.Update()
    poly = triangles.GetOutput()
    total = 0.0
    for c in range(poly.GetNumberOfCells()):
        ids = poly.GetCell(c).GetPointIds()
        a, b, d = (numpy.array(poly.GetPoint(ids.GetId(i))) for i in range(3))
        total += numpy.dot(a, numpy.cross(b, d)) / 6.0
    return abs(total)


def tetrahedra_volumes(grid):
    quality = vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetTetQualityMeasureToVolume()
    quality.Update()
    array = quality.GetOutput().GetCellData().GetArray("Quality")
    return numpy.array([array.GetValue(i) for i in range(array.GetNumberOfTuples())])


def tetrahedralize(surface, **options):
    t = mgm.vtkMGMTetrahedralize()
    t.SetInputData(surface)
    for name, value in options.items():
        getattr(t, "Set" + name)(value)
    t.Update()
    return t


@pytest.mark.parametrize("options", [{}, {"RadiusEdgeRatio": 0.0}, {"MaximumVolume": 0.001}])
def test_sphere_volume_is_filled_exactly(options):
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(16)
    sphere.Update()
    grid = tetrahedralize(sphere.GetOutput(), **options).GetOutput()
    assert grid.GetNumberOfCells() > 0
    assert all(grid.GetCellType(i) == VTK_TETRA for i in range(grid.GetNumberOfCells()))
    volumes = tetrahedra_volumes(grid)
    assert volumes.min() > 0, "an inverted or flat tetrahedron"
    expected = enclosed_volume(sphere.GetOutput())
    assert abs(volumes.sum() - expected) <= 1e-12 * expected * grid.GetNumberOfCells()
    if "MaximumVolume" in options:
        assert grid.GetNumberOfCells() > expected / options["MaximumVolume"]
        assert volumes.max() <= options["MaximumVolume"] * (1 + 1e-9)


def test_a_triangle_soup_is_merged_then_filled():
    """Every triangle with its own three points (an STL, an unmerged export): the copies are
    merged first, then the sphere fills as the merged one does."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(16)
    sphere.Update()
    merged = sphere.GetOutput()
    points, polys = vtkPoints(), vtkCellArray()
    for c in range(merged.GetNumberOfCells()):
        cell = merged.GetCell(c)
        polys.InsertNextCell(cell.GetNumberOfPoints(), [points.InsertNextPoint(merged.GetPoint(cell.GetPointId(i)))
                                                        for i in range(cell.GetNumberOfPoints())])
    soup = vtkPolyData()
    soup.SetPoints(points)
    soup.SetPolys(polys)
    t = tetrahedralize(soup)
    grid = t.GetOutput()
    print("soup of %d points (%d merged away) -> %d tetrahedra" % (
        soup.GetNumberOfPoints(), t.GetNumberOfMergedPoints(), grid.GetNumberOfCells()))
    assert t.GetNumberOfMergedPoints() == soup.GetNumberOfPoints() - merged.GetNumberOfPoints()
    assert t.GetNumberOfRepairedIntersections() == 0
    assert grid.GetNumberOfCells() > 0 and grid.GetNumberOfPoints() >= merged.GetNumberOfPoints()
    expected = enclosed_volume(merged)
    assert abs(tetrahedra_volumes(grid).sum() - expected) <= 1e-12 * expected * grid.GetNumberOfCells()


def test_generated_elephant_fills_the_cgal_surface():
    grid = read_mesh("elephant.vtu").GetOutput()
    volumes = tetrahedra_volumes(grid)
    assert grid.GetNumberOfCells() > 10000 and volumes.min() > 0
    expected = enclosed_volume(read_cgal_surface("elephant.off"))
    assert abs(volumes.sum() - expected) < 1e-9 * expected


def test_dragon_self_intersections_are_repaired():
    """The paper's dragon intersects itself: CGAL repairs it, then TetGen fills it."""
    surface = read_cgal_surface("ChineseDragon-10kv.off")
    refused = mgm.vtkMGMTetrahedralize()
    refused.SetInputData(surface)
    refused.RepairSelfIntersectionsOff()
    errors = Errors(refused)
    refused.Update()
    assert "intersects itself" in errors.text(), errors.text()
    grid = read_mesh("dragon.vtu").GetOutput()
    volumes = tetrahedra_volumes(grid)
    assert grid.GetNumberOfCells() > 30000 and volumes.min() > 0
    boundary = vtkDataSetSurfaceFilter()
    boundary.SetInputData(grid)
    boundary.Update()
    assert abs(volumes.sum() - enclosed_volume(boundary.GetOutput())) < 1e-9 * volumes.sum()


def test_open_surface_is_refused():
    sphere = vtkSphereSource()
    sphere.Update()
    surface = sphere.GetOutput()
    surface.BuildCells()
    surface.DeleteCell(0)  # a hole
    surface.RemoveDeletedCells()
    t = mgm.vtkMGMTetrahedralize()
    t.SetInputData(surface)
    errors = Errors(t)
    t.Update()
    assert "not closed" in errors.text(), errors.text()
    assert t.GetOutput().GetNumberOfCells() == 0


def test_surface_refinement_when_not_preserved():
    sphere = vtkSphereSource()
    sphere.Update()
    kept = tetrahedralize(sphere.GetOutput()).GetOutput()
    refined = tetrahedralize(sphere.GetOutput(), PreserveSurface=False, MaximumVolume=0.0005).GetOutput()
    assert kept.GetNumberOfPoints() >= sphere.GetOutput().GetNumberOfPoints()
    assert refined.GetNumberOfCells() > kept.GetNumberOfCells()
    assert tetrahedra_volumes(refined).min() > 0
