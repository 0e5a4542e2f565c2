# SPDX-License-Identifier: GPL-3.0-or-later
"""Write the demo motion Data/elephant-motion.csv: particles inside the elephant that bend
and twist smoothly over 60 frames, then come back to rest.

    python3 Data/make_elephant_motion.py Data/elephant-motion.csv

Particles: the points of a regular grid that lie inside CGAL's elephant.off (Debian's
libcgal-demo), the grid spacing chosen to give a few dozen. Motion, with s in [0, 1]
along the longest axis (y) and r(f) = sin^2(pi f / 59): a twist about that axis of
angle 35 deg * s * r, then a bend in the y-z plane of angle 25 deg * s * r about the
axis's low end.
"""
import math
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints

from mgm_data import read_cgal_surface

FRAMES = 60
FRAME_TIME = 0.04  # seconds: 25 frames per second
TWIST = math.radians(35.0)
BEND = math.radians(25.0)


def particles_inside(surface, target=40):
    x0, x1, y0, y1, z0, z1 = surface.GetBounds()
    for divisions in range(3, 20):
        step = (y1 - y0) / divisions
        candidates = vtkPoints()
        z = z0 + step / 2
        while z < z1:
            y = y0 + step / 2
            while y < y1:
                x = x0 + step / 2
                while x < x1:
                    candidates.InsertNextPoint(x, y, z)
                    x += step
                y += step
            z += step
        cloud = vtkPolyData()
        cloud.SetPoints(candidates)
        inside = vtkSelectEnclosedPoints()
        inside.SetInputData(cloud)
        inside.SetSurfaceData(surface)
        inside.Update()
        kept = [candidates.GetPoint(i) for i in range(candidates.GetNumberOfPoints()) if inside.IsInside(i)]
        if len(kept) >= target:
            return kept, (y0, y1)
    raise RuntimeError("could not place particles inside the surface")


def moved(p, s, r, y0):
    x, y, z = p
    a = TWIST * s * r  # twist about the y axis
    x, z = x * math.cos(a) - z * math.sin(a), x * math.sin(a) + z * math.cos(a)
    b = BEND * s * r  # bend in the y-z plane about (y0, 0)
    dy = y - y0
    y, z = y0 + dy * math.cos(b) - z * math.sin(b), dy * math.sin(b) + z * math.cos(b)
    return x, y, z


def main(path):
    particles, (y0, y1) = particles_inside(read_cgal_surface("elephant.off"))
    with open(path, "w") as out:
        out.write("# regenerate: python3 Data/make_elephant_motion.py Data/elephant-motion.csv\n")
        out.write("time,id,x,y,z\n")
        for f in range(FRAMES):
            r = math.sin(math.pi * f / (FRAMES - 1)) ** 2
            for i, p in enumerate(particles):
                s = (p[1] - y0) / (y1 - y0)
                out.write("%.2f,%d,%.6f,%.6f,%.6f\n" % ((f * FRAME_TIME,  i) + moved(p, s, r, y0)))
    print("%d particles, %d frames -> %s" % (len(particles), FRAMES, path))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "elephant-motion.csv")
