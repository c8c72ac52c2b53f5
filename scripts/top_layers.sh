#!/usr/bin/env bash
# The top-level layers point down only (docs/architecture.md): engine/ includes nothing of
# agents/, app/ or python/; agents/ nothing of app/ or python/; python/ (the avt module, over
# engine and agents) includes of app/ only app/eval/, because avt.evaluate runs the `avt eval`
# protocol itself rather than a second copy of it. Prints each offending include and fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bad=0
check() {  # folder, pattern of forbidden includes, why
  local hits
  hits=$(grep -rnE "^#include \"($2)" "$1" --include=*.h --include=*.cpp || true)
  if [ -n "$hits" ]; then
    echo "$1/ must not include $2 ($3):" >&2
    echo "$hits" >&2
    bad=1
  fi
}
check engine 'agents/|app/|python/' 'the engine knows nothing above it'
check agents 'app/|python/' 'agents know nothing of the apps'
check python 'app/(cli|studio|train|study|experiment|report|common)/' 'python/ is over engine, agents and the eval protocol'
[ "$bad" -eq 0 ] && echo "engine <- agents <- python (with app/eval) <- app: no include points up"
exit "$bad"
