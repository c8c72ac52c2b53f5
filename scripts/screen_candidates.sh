#!/usr/bin/env bash
# Chooses the shipped DQN among candidate models on validation alone (agents/dqn/README.md,
# "Choosing among runs"). Every episode here is on the 12 training targets with seeds from
# 900001, disjoint from every evaluation protocol's; no held-out target or seed is touched.
#
# Why two stages: the shipped model's held-out losses all happen in the first 35 steps, from far,
# off-centre starts. One protocol validation (12 episodes) sees such a start about once in 300
# episodes, so it cannot tell candidates apart on it. Stage 1 therefore draws 600 short episodes
# from widened starts (scenes/training/wide_starts.json), where losses are 20x as
# frequent; stage 2 runs the protocol's own start distribution at full length on the best.
#   stage 1: wide starts, 50 repeats per target, 100 steps -> early losses (length < 100)
#   stage 2: the K candidates with fewest early losses: base scene, 10 repeats, 1000 steps
#   rule:    highest stage-2 AEL, then a stage-2 AER of at least AER_FLOOR, then fewest stage-1
#            losses, then highest stage-2 AER
# AER_FLOOR (default 550) was fixed before the second round's candidates were trained. The first
# round ranked losses before any AER and chose a robust but imprecise model (agents/dqn/README.md,
# "Choosing among runs"); AER_FLOOR=0 gives the first round's rule back. K may exceed the number
# of candidates, so that stage 2 sees them all and the cut of stage 1 cannot hide a precise one.
# Rows land in OUT/screen.csv as each candidate finishes; a rerun skips finished evaluations.
#   scripts/screen_candidates.sh OUT K LABEL=MODEL...
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?output folder}; keep=${2:?candidates kept for stage 2}; shift 2
avt=${AVT_BIN:-build/bin/avt}
mkdir -p "$out"

evaluate() {  # label model folder scene repeats max_steps
  local dir="$out/$1/$3"
  [ -f "$dir/summary.json" ] && return 0
  "$avt" eval --agent "dqn:$2" --actuator position --split train --seed 900001 --scene "$4" \
    --repeats "$5" --max-steps "$6" --plot-episodes 1 --out "$dir" > "$dir.log" 2>&1
}
losses() { awk -F, -v n="$2" 'NR > 1 && $4 < n { k++ } END { print k + 0 }' "$1/results.csv"; }
field() { python3 -c "import json,sys; print(round(json.load(open(sys.argv[1]))['overall'][sys.argv[2]], 2))" "$1/summary.json" "$2"; }

echo "label,model,wide_early_losses,wide_early_episodes" > "$out/stage1.csv"
for pair in "$@"; do
  label=${pair%%=*}; model=${pair#*=}
  mkdir -p "$out/$label"
  evaluate "$label" "$model" wide_early scenes/training/wide_starts.json 50 100
  echo "$label,$model,$(losses "$out/$label/wide_early" 100),600" | tee -a "$out/stage1.csv"
done

echo "label,model,wide_early_losses,validation_ael,validation_aer" > "$out/screen.csv"
sort -t, -k3,3n "$out/stage1.csv" | grep -v '^label' | head -n "$keep" | while IFS=, read -r label model lost _; do
  evaluate "$label" "$model" validation_x10 scenes/experiments/base.json 10 1000
  echo "$label,$model,$lost,$(field "$out/$label/validation_x10" ael),$(field "$out/$label/validation_x10" aer)" |
    tee -a "$out/screen.csv"
done
# The rule, applied to the stage-2 rows: a column 6 that is 1 where the AER clears the floor.
floor=${AER_FLOOR:-550}
grep -v '^label' "$out/screen.csv" | awk -F, -v f="$floor" '{ print $0 "," ($5 >= f ? 1 : 0) }' |
  sort -t, -k4,4gr -k6,6nr -k3,3n -k5,5gr | head -n 1 | cut -d, -f1,2 |
  sed 's/^/selected: /' | tee "$out/selected.txt"
