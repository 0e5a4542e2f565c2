# SPDX-License-Identifier: GPL-3.0-or-later
"""MGM: map volumetric meshes to point-based motions (Jund et al., Eurographics 2012).

    import mgm
    flood = mgm.vtkMGMFlood()

Every vtkMGM* class of the VTK module MGM::Filters is here. Import it beside the
`vtkmodules` of the VTK it was built with (ParaView 5.11's VTK 9.2).
"""
import vtkmodules.vtkCommonCore  # noqa: F401  (the wrapped classes derive from these)
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .MGMFilters import *  # noqa: F401,F403
from .series import time_steps, write_pvd, write_time_series  # noqa: F401,E402
