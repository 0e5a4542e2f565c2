#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The libFuzzer targets of Testing/Fuzz: installs clang 14 and its fuzzer runtime if
# missing (and a venv with atheris for the Python target), builds them with ASan + UBSan
# (preset "fuzz") and runs each for 10^6 inputs
# (MGM_FUZZ_RUNS to change it). Inputs that crash are written to build-fuzz/Testing/Fuzz/.
set -euo pipefail
MGM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
missing=()
for package in clang-14 libclang-rt-14-dev libomp-14-dev cmake ninja-build python3-venv; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
  as_root apt-get update -q
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
cd "$MGM_ROOT"
# the Python target's venv: the renderer's wheels and atheris
FUZZ_VENV="$HOME/.cache/mgm/fuzz-venv"
if [ ! -x "$FUZZ_VENV/bin/python" ] || ! "$FUZZ_VENV/bin/python" -c "import atheris, vtkmodules" 2>/dev/null; then
  /usr/bin/python3 -m venv "$FUZZ_VENV"
  "$FUZZ_VENV/bin/pip" install -q -r Testing/Fuzz/requirements.txt
fi
cmake --preset fuzz -DMGM_FUZZ_RUNS="${MGM_FUZZ_RUNS:-1000000}" # (not the cached count of an earlier run)
cmake --build --preset fuzz
ctest --preset fuzz
