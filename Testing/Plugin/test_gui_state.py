# SPDX-License-Identifier: GPL-3.0-or-later
"""The ParaView GUI (under Xvfb, from CTest): loads the shipped demo state, as a user opens
it, goes to 80 % of the run, checks that the elephant has moved and the beam is torn, and
saves the layout (both views) as a picture.

    paraview --dr --script=Testing/Plugin/test_gui_state.py --exit   (MGM_STATE, MGM_GUI_PNG set)
"""
import os

from paraview import servermanager
from paraview.simple import FindSource, GetAnimationScene, GetLayout, LoadState, SaveScreenshot

LoadState(os.environ["MGM_STATE"])
mapping = FindSource("MGM Mapping (ACF07-SOFA)")
elephant = FindSource("MGM Motion Map (weighted mean)")
assert mapping is not None and elephant is not None, "the state lacks the beam's MGM Mapping or the elephant's chain"
scene = GetAnimationScene()
at = mapping.TimestepValues[int(0.8 * (len(mapping.TimestepValues) - 1))]
scene.AnimationTime = at
# (its torn mesh is hidden, the view shows its skin: the mesh at that time, as computed)
mapping.UpdatePipeline(at)
torn = mapping.GetClientSideObject().GetOutputDataObject(0)
fragments = torn.GetCellData().GetArray("MGM_Fragment")
assert fragments is not None and fragments.GetRange()[1] >= 1, "the beam is not torn"
skin = servermanager.Fetch(mapping, idx=1)  # MGM Mapping's skin: the beam's own surface, torn and capped
materials = skin.GetCellData().GetArray("MGM_SkinMaterial") if skin else None
assert materials is not None and materials.GetRange()[1] == 1, "the state's skin is not torn and capped"
moved = servermanager.Fetch(elephant).GetPointData().GetArray("MGM_Displacement")
assert moved is not None and moved.GetMaxNorm() > 0.01, "the elephant does not move"
SaveScreenshot(os.environ["MGM_GUI_PNG"], GetLayout(), ImageResolution=[1280, 720])
print("GUI: the state loads, the elephant moves by %.3f, the beam tears into %d pieces" % (
    moved.GetMaxNorm(), int(fragments.GetRange()[1]) + 1))
