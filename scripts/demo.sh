#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The demo: installs what is missing, builds, then maps the elephant onto its CSV motion
# and the beam onto the built-in pull-apart model (torn where its links break); writes out/*.pvd (+ frames) and
# PNG frames in out/png, movies, and out/demo.pvsm (the torn beam as a ParaView state).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
mgm_build
cd "$MGM_ROOT"
/usr/bin/python3 Examples/Python/elephant_demo.py --out "${1:-out}"
# the ParaView state of the torn beam (pvpython renders through X: a virtual one here)
PV_PLUGIN_PATH="$MGM_ROOT/build/lib/paraview-plugins/MGMPlugin" xvfb-run -a pvpython \
  Examples/ParaView/make_demo_state.py "${1:-out}/demo.pvsm"
