#!/usr/bin/env bash
# Installs every Debian package AVT Studio needs; skips the work when all are present.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libbullet-dev libosmesa6-dev libglfw3-dev libimgui-dev
  libassimp-dev libopencv-dev libopencv-contrib-dev libtorch-dev libopenblas0-serial
  nlohmann-json3-dev libcli11-dev libgtest-dev libmeshoptimizer-dev
  ffmpeg gnuplot-nox xvfb xdotool
  slurm-wlm munge
)
# Only call apt when something is missing, so repeated runs are instant.
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
