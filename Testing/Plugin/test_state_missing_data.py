# SPDX-License-Identifier: GPL-3.0-or-later
"""The shipped state (Examples/ParaView/demo.pvsm) opened where its data files are missing:
the state loads, every missing file is named in a message (the particle reader's says
which working directory a relative path was resolved from), nothing crashes, and what can
run does: with Data/ present but no build (no elephant mesh), the beam still tears.

    pvpython test_state_missing_data.py   (under X; PV_PLUGIN_PATH set)
"""
import os
import tempfile

from paraview import servermanager
from paraview.simple import Delete, FindSource, GetSources, LoadState, ResetSession
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

from pv_testing import SOURCE, check

STATE = os.path.join(SOURCE, "Examples", "ParaView", "demo.pvsm")


def open_state_in(directory):
    """Loads the state from `directory` (its relative paths resolve there), updates the
    beam at its last time; the messages printed and the beam's fragment count (or None)."""
    os.chdir(directory)
    console = vtkOutputWindow.GetInstance()
    messages = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(messages)  # the messages while the state loads and runs
    try:
        return load_and_run(messages)
    finally:
        vtkOutputWindow.SetInstance(console)


def load_and_run(messages):
    LoadState(STATE)
    check(FindSource("MGM Mapping (ACF07-SOFA)") is not None and FindSource("MGM Motion Map (weighted mean)") is not None,
          "the state's MGM filters are missing from %s" % sorted(name for name, _ in GetSources()))
    mapping = FindSource("MGM Mapping (ACF07-SOFA)")
    model = FindSource("the beam pulled apart")
    mapping.UpdatePipeline(model.TimestepValues[-1])
    FindSource("MGM Motion Map (weighted mean)").UpdatePipeline(0.5)
    torn = servermanager.Fetch(mapping)
    fragments = torn.GetCellData().GetArray("MGM_Fragment") if torn.GetNumberOfCells() else None
    text = messages.GetOutput()
    ResetSession()
    return text, None if fragments is None else int(fragments.GetRange()[1]) + 1


with tempfile.TemporaryDirectory() as nothing:
    text, pieces = open_state_in(nothing)
    for missing in ("build/Data/elephant.vtu", "Data/beam.vtu", "Data/elephant-motion.csv"):
        check(missing in text, "no message names the missing %s:\n%s" % (missing, text))
    check("relative to the working directory " + os.path.realpath(nothing) in text or
          "relative to the working directory " + nothing in text,
          "the particle reader does not say where it looked:\n%s" % text)
    check(pieces is None, "the beam has cells without its mesh")

with tempfile.TemporaryDirectory() as sources_only:
    os.symlink(os.path.join(SOURCE, "Data"), os.path.join(sources_only, "Data"))
    text, pieces = open_state_in(sources_only)
    check("build/Data/elephant.vtu" in text, "no message names the missing elephant mesh:\n%s" % text)
    check("Data/beam.vtu" not in text and "elephant-motion.csv" not in text,
          "a file that is there is reported missing:\n%s" % text)
    check(pieces is not None and pieces >= 2, "the beam does not tear when only the elephant is missing")
    print("state with missing data: every missing file named, the rest runs (the beam tears into %d)" % pieces)
