#!/usr/bin/env bash
# Times the newcomer's first command, `make demo`, on a fresh Debian machine: a debootstrap
# chroot of bookworm with only what a new machine has (compiler, CMake, make, git,
# GoogleTest), this machine's apt sources, and a clean clone of the repository. apt, the
# build and the demo run all count, as a newcomer would wait for them.
#   sudo scripts/fresh_machine_demo.sh [ROOT] [REV]   (default /work/chroot_demo, HEAD)
# Prints one line per phase and the total; the log of the run is ROOT/root/make_demo.log.
# Debootstrap itself is not timed: it stands in for the machine that is already there.
set -euo pipefail
root=${1:-/work/chroot_demo}
rev=${2:-HEAD}
repo=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)
[ "$(id -u)" -eq 0 ] || { echo "fresh_machine_demo.sh: needs root (debootstrap, chroot)" >&2; exit 2; }
command -v debootstrap >/dev/null || apt-get install -y -qq debootstrap

# The fresh machine, as the brief describes it: the compiler, CMake and GoogleTest only.
if [ ! -x "$root/usr/bin/g++" ]; then
  debootstrap --variant=minbase \
    --include=g++,cmake,make,git,ca-certificates,libgtest-dev,libgmock-dev,libbenchmark-dev,sudo \
    bookworm "$root" http://deb.debian.org/debian
fi
if chroot "$root" dpkg-query -W libtorch-dev >/dev/null 2>&1; then
  echo "fresh_machine_demo.sh: $root already has the project's packages; give a new ROOT" >&2
  exit 2
fi
# Same mirrors and apt settings as this machine, so apt downloads what CI's machine would.
cp /etc/resolv.conf "$root/etc/"
rm -f "$root/etc/apt/sources.list"
cp /etc/apt/sources.list.d/*.sources "$root/etc/apt/sources.list.d/"
cp /etc/apt/apt.conf.d/99* "$root/etc/apt/apt.conf.d/" 2>/dev/null || true
mountpoint -q "$root/proc" || mount -t proc proc "$root/proc"
mountpoint -q "$root/dev" || mount --bind /dev "$root/dev"
trap 'umount "$root/proc" "$root/dev" 2>/dev/null || true' EXIT

rm -rf "$root/root/avt"
git clone -q "$repo" "$root/root/avt"
git -C "$root/root/avt" checkout -q "$rev"
echo "commit $(git -C "$root/root/avt" rev-parse --short HEAD), $(nproc) cores, $(date -u +%FT%TZ)"

# One command, as the README gives it; the phases are read off its log's timestamps.
chroot "$root" bash -c 'cd /root/avt && start=$(date +%s.%N) &&
  { make demo 2>&1 | while IFS= read -r line; do printf "%s %s\n" "$(date +%s.%N)" "$line"; done; } > /root/make_demo.log;
  rc=${PIPESTATUS[0]}; end=$(date +%s.%N); echo "$start $end $rc" > /root/make_demo.times'
read -r start end rc < "$root/root/make_demo.times"
log="$root/root/make_demo.log"
first_cmake=$(grep -m1 -- "cmake -S" "$log" | cut -d' ' -f1)
first_run=$(grep -m1 -- "bin/avt run" "$log" | cut -d' ' -f1)
awk -v s="$start" -v c="$first_cmake" -v r="$first_run" -v e="$end" -v rc="$rc" 'BEGIN {
  printf "apt (scripts/setup.sh --demo): %6.1f s\n", c - s;
  printf "configure and build:           %6.1f s\n", r - c;
  printf "demo run:                      %6.1f s\n", e - r;
  printf "make demo in all:              %6.1f s (%.1f min), exit %d\n", e - s, (e - s) / 60, rc }'
tail -3 "$log" | cut -d' ' -f2-
exit "$rc"
