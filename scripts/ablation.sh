#!/usr/bin/env bash
# The DQN learner ablation at an equal wall-clock budget (agents/dqn/README.md, "Ablation"):
# each variant trains for BUDGET minutes with the shipped recipe plus its flags, validating
# every 25 episodes on the training targets (never the held-out ones). Variants run two at a
# time, one torch thread each, so a pair shares the machine evenly; ABLATION_PARALLEL=1 runs
# them one after another, leaving a core free. AVT_BIN names the binary (default build/bin/avt;
# point it at a copy so a rebuild cannot change a running ablation).
#   scripts/ablation.sh BUDGET_MIN OUT VARIANT...   (variants: baseline all double dueling nstep per shift)
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:?budget in minutes}; out=${2:?output folder}; shift 2
avt=${AVT_BIN:-build/bin/avt}
parallel=${ABLATION_PARALLEL:-2}
flags() {
  case "$1" in
    baseline) echo "" ;;
    all) echo "--double --dueling --n-step 3 --per --augment-shift 4" ;;
    double) echo "--double" ;;
    dueling) echo "--dueling" ;;
    nstep) echo "--n-step 3" ;;
    per) echo "--per" ;;
    shift) echo "--augment-shift 4" ;;
    *) echo "unknown variant $1" >&2; exit 2 ;;
  esac
}
run_variant() {
  local v=$1
  mkdir -p "$out/$v"
  # shellcheck disable=SC2046
  "$avt" train --net convnet --input rgbd --targets train --reward original --episodes 300 --threads 1 \
    --eval-every 25 --validate train --wall-budget-min "$budget" $(flags "$v") --out "$out/$v" \
    $( [ -f "$out/$v/checkpoint.avtdqn" ] && echo --resume ) > "$out/$v/console.log" 2>&1
}
set -- "$@"
while [ $# -gt 0 ]; do
  run_variant "$1" &
  if [ $# -gt 1 ] && [ "$parallel" -gt 1 ]; then run_variant "$2" & shift; fi
  shift
  wait
done
