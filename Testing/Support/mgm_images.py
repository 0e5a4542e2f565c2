# SPDX-License-Identifier: GPL-3.0-or-later
"""Image baselines for the tests: render through the OSMesa renderer, compare with
Testing/Baseline/<name>.png. Set MGM_UPDATE_BASELINES=1 to write the baselines instead
(then look at every one before committing it)."""
import os
import shutil
import subprocess

from mgm.sheets import render_python  # the render venv's interpreter
from mgm_testing import SOURCE_DIR

RENDERER = os.path.join(SOURCE_DIR, "Testing", "Render", "mgm_render.py")
BASELINES = os.path.join(SOURCE_DIR, "Testing", "Baseline")
THRESHOLD = 0.002  # largest fraction of pixels that may differ by more than 24/255


def render(data_files, png, *options):
    """Render one file, or several (a list) as panels with --grid."""
    files = [str(f) for f in data_files] if isinstance(data_files, list) else [str(data_files)]
    subprocess.run([render_python(), RENDERER, "render"] + files + ["-o", str(png)] + list(options),
                   check=True, capture_output=True, text=True)
    return str(png)


def compare(png, baseline, diff=None, threshold=THRESHOLD):
    """(exit status, what the comparison printed)."""
    command = [render_python(), RENDERER, "compare", str(png), str(baseline), "--threshold", str(threshold)]
    if diff:
        command += ["--diff", str(diff)]
    result = subprocess.run(command, capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def assert_matches_baseline(png, name, tmp_path):
    baseline = os.path.join(BASELINES, name + ".png")
    if os.environ.get("MGM_UPDATE_BASELINES") == "1":
        shutil.copyfile(png, baseline)
        return
    assert os.path.exists(baseline), "no baseline %s: run with MGM_UPDATE_BASELINES=1 and look at it" % baseline
    status, output = compare(png, baseline, diff=tmp_path / (name + "-diff.png"))
    assert status == 0, "%s differs from its baseline (%s; image %s): %s" % (name, baseline, png, output)
