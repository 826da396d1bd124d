#!/usr/bin/env bash
# Installs Mountwise's build and test dependencies from Debian's packages.
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
# kicad-demos: real KiCad 6 boards for the board-import tests (tests/core/io/run_kicad_demos.sh).
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build pkg-config git python3 python3-numpy python3-scipy \
  libeigen3-dev libccd-dev libcgal-dev libgmp-dev libmpfr-dev \
  libglfw3-dev libglm-dev libimgui-dev libstb-dev libgl-dev libgl1-mesa-dri libtinygltf-dev libopenmesh-dev \
  catch2 coinor-libclp-dev clang-format-14 dpkg-dev desktop-file-utils \
  xvfb xauth xdotool imagemagick admesh prusa-slicer unzip clang-14 libclang-rt-14-dev \
  kicad-demos
# The shared checker needs numpy in whichever python3 is first on PATH (pyenv shims may shadow Debian's).
python3 -c "import numpy" 2>/dev/null || python3 -m pip install -q numpy || true
# With scipy the shared checker is fast on imported meshes (more than 64 hull points).
python3 -c "import scipy" 2>/dev/null || python3 -m pip install -q scipy || true
