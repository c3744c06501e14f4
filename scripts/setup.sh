#!/usr/bin/env bash
# Installs the Debian 12 packages shadergrade needs, and nothing when all of
# them are there already. Run as root or with sudo available.
#   scripts/setup.sh          what building and checking needs
#   scripts/setup.sh --test   also what the test suite needs
#   scripts/setup.sh --sanitize  also what `make sanitize` and `make fuzz` need
set -euo pipefail

packages=(
  cmake make g++ pkg-config
  libosmesa6-dev          # headless Mesa (llvmpipe, softpipe) through OSMesa
  libegl-dev              # headless Mesa through EGL: headers and egl.pc (libegl1, glvnd's loader)
  libegl-mesa0            # Mesa's EGL behind glvnd's libEGL (brings libgbm1; libgbm-dev is not needed)
  libgl1-mesa-dri         # the Gallium drivers EGL loads (swrast_dri.so: llvmpipe, softpipe)
  glslang-dev             # GLSL validation
  glslang-tools           # glslang's CMake config names glslangValidator; without it configuring fails
  libglm-dev
  libopenimageio-dev      # image files of every format
  libpng-dev              # PNG files, read and written in-process
  libtomlplusplus-dev     # sheet specs
  nlohmann-json3-dev
  libcli11-dev
  libtinyobjloader-dev
  libxxhash-dev           # content hashes for the caches
  libarchive-dev          # unpacking students' .zip and .tar.gz submissions
  libglfw3-dev            # the window of `shadergrade view`
  libgtest-dev
  libbenchmark-dev
)
test_packages=(
  chromium                # headless browser that loads report.html in the tests
  xvfb xdotool            # a virtual display and key presses for the viewer's test
)
sanitize_packages=(
  clang                   # AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer
  libclang-rt-14-dev      # their runtimes (clang only recommends them)
)
if [[ ${1:-} == --test ]]; then
  packages+=("${test_packages[@]}")
elif [[ ${1:-} == --sanitize ]]; then
  packages+=("${sanitize_packages[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing ${missing[*]}"
sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install ${missing[*]}" >&2; exit 2; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
