#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every benchmark in one table (Testing/Benchmark/mgm_benchmarks.py): each work through the
# vtkMGM* filter, the core alone and a peer, in one run, with its goal. Installs what is
# missing and builds first. Takes a few minutes; --quick checks that everything runs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
mgm_build
cd "$MGM_ROOT"
export PYTHONPATH="$MGM_ROOT/build/lib/python3.11/site-packages${PYTHONPATH:+:$PYTHONPATH}"
/usr/bin/python3 Testing/Benchmark/mgm_benchmarks.py --build "$MGM_ROOT/build" "$@"
