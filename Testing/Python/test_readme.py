# SPDX-License-Identifier: GPL-3.0-or-later
"""Every Python snippet of the README runs as printed, from a directory laid out as the
repository root after the quick start (Data/ and build/), with /usr/bin/python3 or, for
the ParaView ones, pvpython; and what they print says they did their work."""
import os
import re
import subprocess
import sys

import pytest
from mgm_testing import BUILD_DIR, SOURCE_DIR


def snippets():
    text = open(os.path.join(SOURCE_DIR, "README.md")).read()
    found = []
    for match in re.finditer(r"^( *)```python\n(.*?)^\1```", text, re.S | re.M):
        indent = len(match.group(1))
        code = "\n".join(line[indent:] for line in match.group(2).splitlines())
        line = text[:match.start()].count("\n") + 1
        found.append((line, code))
    return found


SNIPPETS = snippets()
EXPECTED = {"fragments": r"^([2-9]|\d\d+) fragments$", "masses": r"^\d+ masses$"}


def test_the_readme_has_its_snippets():
    assert len(SNIPPETS) >= 4


@pytest.mark.parametrize("line,code", SNIPPETS, ids=["README.md:%d" % line for line, _ in SNIPPETS])
def test_snippet_runs_as_printed(tmp_path, line, code):
    os.symlink(os.path.join(SOURCE_DIR, "Data"), tmp_path / "Data")
    os.symlink(BUILD_DIR, tmp_path / "build")
    script = tmp_path / "snippet.py"
    script.write_text(code + "\n")
    interpreter = "pvpython" if "paraview.simple" in code else sys.executable
    # as the README says to run them: the build's package on PYTHONPATH, nothing else
    env = dict(os.environ, PYTHONPATH="build/lib/python%d.%d/site-packages" % sys.version_info[:2])
    done = subprocess.run([interpreter, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, "README.md:%d failed\n%s\n%s" % (line, done.stdout, done.stderr[-3000:])
    for word, pattern in EXPECTED.items():
        if word in code:
            printed = done.stdout.strip().splitlines()[-1]
            assert re.match(pattern, printed), "README.md:%d printed %r" % (line, printed)
