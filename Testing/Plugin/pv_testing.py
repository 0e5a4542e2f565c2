# SPDX-License-Identifier: GPL-3.0-or-later
"""What the pvpython / pvbatch tests share: the source directory and a check that fails
the script with its message."""
import os
import sys

SOURCE = os.environ.get("MGM_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def check(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)


def data(name):
    """A committed file of Data/."""
    return os.path.join(SOURCE, "Data", name)
