# SPDX-License-Identifier: GPL-3.0-or-later
"""Contact sheets (mgm.contact_sheet, python3 -m mgm.sheets, pvpython): one motion x N
settings -> one labelled image or a movie of every frame."""
import os
import struct
import re
import subprocess
import sys

import pytest
from mgm_images import render_python
from mgm_testing import BUILD_DIR, data_file, read_mesh

import mgm

BEAM, MOTION = data_file("beam.vtu"), data_file("beam-motion.csv")
PANEL = (200, 150)


def png_size(path):
    """Width and height from the PNG header (IHDR)."""
    with open(path, "rb") as f:
        header = f.read(24)
    assert header[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", header[16:24])


def environment():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(BUILD_DIR, "lib", "python3.11", "site-packages")
    return env


def test_a_sheet_has_a_panel_per_setting_under_a_title_over_a_colour_bar(tmp_path):
    out = mgm.contact_sheet(BEAM, MOTION, ["MHHR07", "ACF07-SOFA", "Fig8-SplineRBF-Smooth"], tmp_path / "sheet.png",
                            title="three mappings", columns=3, size=PANEL, workdir=tmp_path)
    # 3 x 1 panels, plus the title (0.13 of a panel's height) and the colour bar (0.2)
    assert png_size(out) == (3 * PANEL[0], PANEL[1] + round(0.13 * PANEL[1]) + round(0.2 * PANEL[1]))
    panels = sorted(f for f in os.listdir(tmp_path) if f.startswith("panel_"))
    assert panels == ["panel_00.vtu", "panel_01.vtu", "panel_02.vtu"]


def test_settings_may_be_functions_and_data_shown_as_they_are(tmp_path):
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(MOTION)
    rest = read_mesh("beam.vtu").GetOutput()
    settings = [("particles", reader), ("rest", rest),
                ("nearest, mean", lambda flood, filter, motion, tear: motion.SetMethodToMean())]
    out = mgm.contact_sheet(BEAM, reader, settings, tmp_path / "sheet.png", size=PANEL, workdir=tmp_path)
    assert png_size(out) == (2 * PANEL[0], 2 * PANEL[1] + round(0.2 * PANEL[1]))  # 2 x 2, no title
    assert sorted(f for f in os.listdir(tmp_path) if f.startswith("panel_")) == [
        "panel_00.vtp", "panel_01.vtu", "panel_02.vtu"]


def test_a_movie_has_every_frame(tmp_path):
    out = mgm.contact_sheet(BEAM, MOTION, ["MHHR07", "Fig8-SplineRBF-Smooth"], tmp_path / "sheet.gif", movie=True,
                            size=PANEL)
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(MOTION)
    frames = subprocess.run([render_python(), "-c", "import imageio.v2 as i, sys; print(len(i.mimread(sys.argv[1])))",
                             out], capture_output=True, text=True, check=True).stdout
    assert int(frames) == len(mgm.time_steps(reader))


def test_an_mp4_is_h264_with_every_frame(tmp_path):
    """The MP4, made through Debian's ffmpeg, probed by its ffprobe: H.264, every frame."""
    out = mgm.contact_sheet(BEAM, MOTION, ["MHHR07"], tmp_path / "sheet.mp4", movie=True, size=(161, 121))
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                            "stream=codec_name,nb_read_frames,width,height", "-of", "csv=p=0", str(out)],
                           capture_output=True, text=True, check=True).stdout.strip().split(",")
    reader = mgm.vtkMGMParticleReader()
    reader.SetFileName(MOTION)
    codec, width, height, frames = probe[0], int(probe[1]), int(probe[2]), int(probe[3])
    assert codec == "h264" and width % 2 == 0 and height % 2 == 0, probe
    assert frames == len(mgm.time_steps(reader)), probe
    # written by the system's ffmpeg (its libavformat's version tags the file)
    encoder = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "format_tags=encoder", "-of", "csv=p=0",
                              str(out)], capture_output=True, text=True, check=True).stdout.strip()
    libavformat = re.search(r"libavformat\s+(\d+)\.\s*(\d+)\.\s*(\d+)",
                            subprocess.run(["ffmpeg", "-version"], capture_output=True, text=True).stdout)
    assert encoder == "Lavf%s.%s.%s" % libavformat.groups(), (encoder, libavformat.group(0))


def test_bad_settings_are_told():
    with pytest.raises(ValueError, match="no preset named 'SOFA'.*ACF07-SOFA"):
        mgm.contact_sheet(BEAM, MOTION, ["SOFA"], "never.png")
    with pytest.raises(ValueError, match="no settings"):
        mgm.contact_sheet(BEAM, MOTION, [], "never.png")
    with pytest.raises(FileNotFoundError, match="no such file"):
        mgm.contact_sheet("missing.vtu", MOTION, ["MHHR07"], "never.png")


def test_the_command_line(tmp_path):
    listing = subprocess.run([sys.executable, "-m", "mgm.sheets", "--list"], env=environment(),
                             capture_output=True, text=True, check=True).stdout
    assert all(p.name in listing for p in mgm.presets())
    out = tmp_path / "cli.png"
    done = subprocess.run([sys.executable, "-m", "mgm.sheets", BEAM, MOTION, "MHHR07", "AOW08", "-o", str(out),
                           "--size", "160", "120"], env=environment(), capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "RuntimeWarning" not in done.stderr
    assert png_size(out) == (320, 120 + round(0.2 * 120))
    bad = subprocess.run([sys.executable, "-m", "mgm.sheets", BEAM, MOTION, "nope"], env=environment(),
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "the presets are: MKN04" in bad.stderr


def test_pvpython(tmp_path):
    out = tmp_path / "pv.png"
    script = "import mgm; mgm.contact_sheet(%r, %r, ['MHHR07'], %r, size=(160, 120))" % (BEAM, MOTION, str(out))
    done = subprocess.run(["pvpython", "-c", script], env=environment(), capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert png_size(out) == (160, 120 + round(0.2 * 120))
