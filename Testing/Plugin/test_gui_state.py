# SPDX-License-Identifier: GPL-3.0-or-later
"""The ParaView GUI (under Xvfb, from CTest): loads the demo's state file, as a user opens
it, then checks the torn beam at the last time step and saves the view as a picture.

    paraview --dr --script=Testing/Plugin/test_gui_state.py --exit   (MGM_STATE, MGM_GUI_PNG set)
"""
import os

from paraview import servermanager
from paraview.simple import FindSource, GetActiveView, GetAnimationScene, LoadState, SaveScreenshot

LoadState(os.environ["MGM_STATE"])
mapping = FindSource("MGM Mapping (ACF07-SOFA)")
assert mapping is not None, "the state has no MGM Mapping"
scene = GetAnimationScene()
scene.AnimationTime = mapping.TimestepValues[int(0.8 * (len(mapping.TimestepValues) - 1))]
torn = servermanager.Fetch(mapping)
fragments = torn.GetCellData().GetArray("MGM_Fragment")
assert fragments is not None and fragments.GetRange()[1] >= 1, "the beam is not torn"
SaveScreenshot(os.environ["MGM_GUI_PNG"], GetActiveView(), ImageResolution=[1280, 720])
print("GUI: the state loads, the beam tears into %d pieces" % (int(fragments.GetRange()[1]) + 1))
