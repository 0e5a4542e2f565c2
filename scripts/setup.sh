#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what MGM needs on Debian 12 (as root, or through sudo), then configures and
# builds it through the CMake presets. Idempotent: what is there is skipped.
#   scripts/setup.sh            install + configure + build (preset "default")
# Sourced by scripts/demo.sh and scripts/test.sh.
set -euo pipefail
MGM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
MGM_RENDER_VENV="${HOME}/.cache/mgm/render-venv"
MGM_BLENDER_VENV="${HOME}/.cache/mgm/blender-venv"

# Debian packages: ParaView 5.11 (its VTK 9.2) for the module, the plugin and pvpython;
# CGAL, TetGen, Eigen, OpenMP (libgomp comes with g++); test tools; Mesa's OSMesa for
# the headless renderer; Xvfb for the ParaView GUI test and the demo's state file; Qt's
# help and XML tools for the plugin's help pages; CGAL's data (libcgal-demo) for the
# meshes the build makes; the X and GL libraries that Blender's bpy module links.
MGM_APT_PACKAGES=(
  cmake ninja-build g++ pkg-config
  paraview paraview-dev python3-paraview libopenmpi-dev
  libcgal-dev libcgal-demo libtet1.5-dev libeigen3-dev
  libgtest-dev googletest python3-pytest python3-numpy python3-scipy python3-venv
  libosmesa6 xvfb xauth x11-utils ffmpeg
  qtbase5-dev qttools5-dev qtxmlpatterns5-dev-tools
  libx11-6 libxext6 libxrender1 libxfixes3 libxi6 libxkbcommon0 libsm6 libice6 libgl1
)

mgm_as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

mgm_install_packages() {
  local missing=()
  for package in "${MGM_APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "mgm: installing ${missing[*]}"
    mgm_as_root apt-get update -q
    mgm_as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

# A venv from a pinned requirements file, made again when the file changes.
mgm_install_venv() {
  local venv="$1" requirements="$2" what="$3"
  if [ -x "$venv/bin/python" ] && [ -f "$venv/.requirements" ] && cmp -s "$requirements" "$venv/.requirements"; then
    return
  fi
  echo "mgm: creating the $what venv in $venv"
  rm -rf "$venv"
  /usr/bin/python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check -r "$requirements"
  cp "$requirements" "$venv/.requirements"
}
# The render venv: the vtk wheel renders through OSMesa (ParaView 5.11's VTK needs X), and
# Pixar's usd-core writes the USD stages (mgm.usd). The Blender venv: Blender as a Python
# module (bpy), which opens those stages in the tests (Debian's Blender is built without USD).
mgm_install_venvs() {
  mgm_install_venv "$MGM_RENDER_VENV" "$MGM_ROOT/Testing/Render/requirements.txt" render
  mgm_install_venv "$MGM_BLENDER_VENV" "$MGM_ROOT/Testing/Blender/requirements.txt" Blender
}

mgm_build() {
  cd "$MGM_ROOT"
  cmake --preset default
  cmake --build --preset default
}

mgm_install_packages
mgm_install_venvs
if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  mgm_build
fi
