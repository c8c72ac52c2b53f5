#!/usr/bin/env bash
# Installs every Debian package AVT Studio needs; skips the work when all are present.
#   scripts/setup.sh          everything: build, tests, studio tests, Slurm tests
#   scripts/setup.sh --demo   what building and running `avt` needs (make demo)
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libbullet-dev libegl-dev libegl-mesa0 libosmesa6-dev libglfw3-dev libimgui-dev
  libassimp-dev libopencv-dev libopencv-contrib-dev libtorch-dev libopenblas0-serial
  nlohmann-json3-dev libcli11-dev libgtest-dev libmeshoptimizer-dev libstb-dev
  ffmpeg gnuplot-nox
  python3-dev python3-numpy python3-pybind11 pybind11-dev
)
# The tests also drive the studio's window (Xvfb, xdotool) and a real single-node Slurm, and
# build the sanitizer and fuzzer tree with clang (its ASan, UBSan and libFuzzer runtimes).
if [ "${1:-}" != "--demo" ]; then
  packages+=(xvfb xdotool slurm-wlm munge python3-pytest python3-torch python3-cloudpickle python3-typing-extensions clang libclang-rt-14-dev)
fi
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
