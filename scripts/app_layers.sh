#!/usr/bin/env bash
# The include graph between app folders (one library each, app/CMakeLists.txt): prints each
# edge "from to" and fails when the graph has a cycle. tsort (coreutils) finds the cycles.
set -euo pipefail
cd "$(dirname "$0")/.."
edges=$(grep -rE '^#include "app/[a-z_]+/' app --include=*.h --include=*.cpp |
  sed -E 's#^app/([a-z_]+)/[^:]*:\#include "app/([a-z_]+)/.*#\1 \2#' | awk '$1 != $2' | sort -u)
echo "$edges"
if ! echo "$edges" | tsort > /dev/null 2> /tmp/app_layers.$$; then
  echo "app folders include each other in a cycle:" >&2
  cat /tmp/app_layers.$$ >&2
  rm -f /tmp/app_layers.$$
  exit 1
fi
rm -f /tmp/app_layers.$$
echo "no cycle between app folders"
