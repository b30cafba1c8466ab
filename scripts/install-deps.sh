#!/usr/bin/env bash
# Installs the Debian 12 packages replan builds, runs and tests with, if any is missing.
set -euo pipefail

packages=(
  cmake g++ make pkg-config git          # toolchain
  libimgui-dev libglfw3-dev libgl-dev    # GUI: Dear ImGui 1.86, GLFW, OpenGL
  libosmesa6-dev libstb-dev zlib1g-dev   # headless rendering and PNG writing (zlib: fast PNG encoder)
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev  # MP4 / WebM / GIF export (FFmpeg 5.1)
  ffmpeg                                 # ffprobe, for checking exported videos by hand
  catch2 libbenchmark-dev                # tests and micro-benchmarks
  xvfb xauth xdotool imagemagick         # GUI smoke test under a virtual display
  clang libclang-rt-14-dev               # sanitizers and libFuzzer
  fonts-dejavu-core                      # readable cell numbers and presentation mode
  libtomlplusplus-dev                    # lesson files (TOML)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "replan: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  echo "replan: missing packages and not root; run: sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
