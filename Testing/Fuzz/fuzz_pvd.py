# SPDX-License-Identifier: GPL-3.0-or-later
"""Fuzz target (atheris, libFuzzer for Python): the .pvd series reader of the headless
renderer (Testing/Render/mgm_render.py, a documented user tool): frame_files and
frame_times on any bytes as a .pvd file. A bad series must end in its UsageError (a clear
message); anything else escaping is a bug.

    python fuzz_pvd.py -runs=1000000 corpus/PVD      (atheris in the fuzz venv: scripts/fuzz.sh)
"""
import os
import sys
import tempfile

import atheris

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Render"))
with atheris.instrument_imports(include=["mgm_render"]):
    import mgm_render  # noqa: E402

SERIES = os.path.join(tempfile.mkdtemp(prefix="mgm-fuzz-pvd-"), "series.pvd")


def TestOneInput(data):  # noqa: N802 (atheris' name)
    with open(SERIES, "wb") as f:
        f.write(data)
    try:
        files = mgm_render.frame_files(SERIES)
        times = mgm_render.frame_times(SERIES)
    except mgm_render.UsageError:
        return
    if len(files) != len(times) or any(not isinstance(f, str) for f in files):
        raise RuntimeError("frame_files and frame_times disagree: %d files, %d times" % (len(files), len(times)))


if __name__ == "__main__":
    atheris.Setup(sys.argv, TestOneInput)
    atheris.Fuzz()
