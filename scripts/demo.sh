#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The demo: installs what is missing, builds, then maps the elephant onto its CSV motion
# and the beam onto the built-in pull-apart model (torn where its links break); writes
# out/*.pvd (+ frames), PNG frames in out/png and movies. The same scenes ship as a
# ParaView state, Examples/ParaView/demo.pvsm.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
mgm_build
cd "$MGM_ROOT"
/usr/bin/python3 Examples/Python/elephant_demo.py --out "${1:-out}"
echo "in ParaView: PV_PLUGIN_PATH=build/lib/paraview-plugins/MGMPlugin paraview --state=Examples/ParaView/demo.pvsm"
