# SPDX-License-Identifier: GPL-3.0-or-later
"""pytest fixtures; the helpers the tests share are in Testing/Support/mgm_testing.py."""
import pytest
from mgm_testing import read_mesh


@pytest.fixture
def beam():
    return read_mesh("beam.vtu")
