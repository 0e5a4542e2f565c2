#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole test suite: installs what is missing, configures, builds, runs every test
# (the CMake workflow preset "default"). CI runs exactly this.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$MGM_ROOT"
cmake --workflow --preset default
