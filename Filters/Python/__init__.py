# SPDX-License-Identifier: GPL-3.0-or-later
"""MGM: map volumetric meshes to point-based motions (Jund et al., Eurographics 2012).

    import mgm
    flood = mgm.vtkMGMFlood()

Every vtkMGM* class of the VTK module MGM::Filters is here. Import it beside the
`vtkmodules` of the VTK it was built with (ParaView 5.11's VTK 9.2).
"""
import os

# OpenMP threads that wait at a barrier sleep instead of spinning, so that the parallel
# loops keep their speed when another process shares the cores (libgomp reads this when it
# is first loaded: here, unless the process loaded it before; set OMP_WAIT_POLICY to choose)
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import vtkmodules.vtkCommonCore  # noqa: E402,F401  (the wrapped classes derive from these)
import vtkmodules.vtkCommonDataModel  # noqa: E402,F401
import vtkmodules.vtkCommonExecutionModel  # noqa: E402,F401

from .MGMFilters import *  # noqa: E402,F401,F403
from .presets import Preset, apply_preset, particle_spacing, presets  # noqa: F401,E402
from .series import time_steps, write_pvd, write_time_series  # noqa: F401,E402


def write_usd(algorithm, path, **options):
    """Every frame of an MGM output as a USD stage for Blender, Houdini or Maya (mgm.usd, which
    is also the command line: python3 -m mgm.usd series.pvd out.usdc)."""
    from . import usd  # on demand, like contact_sheet

    return usd.write_usd(algorithm, path, **options)


def contact_sheet(mesh, particles, settings, output, **options):
    """One motion under several settings as one labelled image or movie (mgm.sheets, which
    is also the command line: python3 -m mgm.sheets --help)."""
    from . import sheets  # on demand: `python3 -m mgm.sheets` then runs it once

    return sheets.contact_sheet(mesh, particles, settings, output, **options)
