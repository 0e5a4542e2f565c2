# SPDX-License-Identifier: GPL-3.0-or-later
"""Every code block of the README and of docs/ runs as printed, from a directory laid out
as the repository's root after the quick start (Data/, build/, Examples/, Testing/ and the
demo's out/, here the demo of 3 frames): Python with /usr/bin/python3 or, for the ParaView
ones, pvpython; shell with bash. The blocks that install, build, benchmark or open the GUI
(scripts/*.sh, cmake, ctest, build/bin benchmarks, paraview) are not run: the files they
name must exist. What the blocks print says they did their work."""
import glob
import os
import re
import shlex
import subprocess
import sys

import pytest
from mgm_testing import BUILD_DIR, SOURCE_DIR

DOCUMENTS = ["README.md"] + sorted(os.path.relpath(p, SOURCE_DIR) for p in glob.glob(os.path.join(SOURCE_DIR, "docs", "*.md")))
NOT_RUN = re.compile(r"^\s*(scripts/\w+\.sh|cmake |ctest |build/bin/MGMBenchmark|\S*=\S* *paraview |paraview )", re.M)


def blocks():
    found = []
    for document in DOCUMENTS:
        text = open(os.path.join(SOURCE_DIR, document)).read()
        for match in re.finditer(r"^( *)```(python|sh)\n(.*?)^\1```", text, re.S | re.M):
            indent = len(match.group(1))
            code = "\n".join(line[indent:] for line in match.group(3).splitlines())
            line = text[:match.start()].count("\n") + 1
            found.append(("%s:%d" % (document, line), match.group(2), code))
    return found


BLOCKS = blocks()
EXPECTED = {"fragments": r"^([2-9]|\d\d+) fragments$", "masses": r"^\d+ masses$", "frames": r"^[1-9]\d* frames\b",
            "fell back": r"^\d+ points, .* 0 fell back to the mean$"}


def test_the_readme_and_the_docs_have_their_blocks():
    assert sum(1 for where, _, _ in BLOCKS if where.startswith("README.md")) >= 3
    assert len({where.split(":")[0] for where, _, _ in BLOCKS}) >= 8


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    """The repository's root as a user has it after the quick start: the sources, the build
    and the demo's output (a demo of 3 frames)."""
    directory = tmp_path_factory.mktemp("root")
    for name in ("Data", "Examples", "Testing", "scripts", "docs", "README.md"):
        os.symlink(os.path.join(SOURCE_DIR, name), directory / name)
    os.symlink(BUILD_DIR, directory / "build")
    subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "Examples", "Python", "elephant_demo.py"), "--frames", "3",
                    "--out", str(directory / "out")], check=True, capture_output=True, timeout=600)
    return directory


@pytest.mark.parametrize("where,language,code", BLOCKS, ids=[where for where, _, _ in BLOCKS])
def test_block_runs_as_printed(root, tmp_path, where, language, code):
    if language == "sh" and NOT_RUN.search(code):
        for word in shlex.split(code, comments=True):
            if re.match(r"^(scripts|Examples|Testing|Data)/[\w./-]+$", word):
                assert os.path.exists(os.path.join(SOURCE_DIR, word)), "%s names %s, which is not there" % (where, word)
        return
    script = tmp_path / ("block.py" if language == "python" else "block.sh")
    script.write_text(code + "\n")
    if language == "python":
        command = ["pvpython" if "paraview.simple" in code else sys.executable, str(script)]
    else:
        command = ["bash", "-e", str(script)]
    # as the README says to run them: the build's package on PYTHONPATH, nothing else
    env = dict(os.environ, PYTHONPATH="build/lib/python%d.%d/site-packages" % sys.version_info[:2])
    done = subprocess.run(command, cwd=root, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, "%s failed\n%s\n%s" % (where, done.stdout[-3000:], done.stderr[-3000:])
    for word, pattern in EXPECTED.items():
        if language == "python" and word in code and "print(" in code:
            printed = done.stdout.strip().splitlines()[-1]
            assert re.match(pattern, printed), "%s printed %r" % (where, printed)


def test_every_link_of_the_readme_and_the_docs_names_a_file_there():
    broken = []
    for document in DOCUMENTS:
        text = open(os.path.join(SOURCE_DIR, document)).read()
        for match in re.finditer(r'\]\(([^)#]+)(#[^)]*)?\)|src="([^"]+)"', text):
            target = match.group(1) or match.group(3)
            if not target.startswith(("http://", "https://")) and not os.path.exists(
                    os.path.join(SOURCE_DIR, os.path.dirname(document), target)):
                broken.append("%s -> %s" % (document, target))
    assert not broken, "links to nothing: " + ", ".join(broken)
