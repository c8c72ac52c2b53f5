#!/bin/bash
# The student selection of agents/README.md ("Plan"): every candidate's model_selected.avtdqn
# under four validation conditions on the 12 training targets (1 episode each, seeds from
# 900001: never a held-out target or seed), then the plan's rule (scripts/select_student.py).
# Usage: scripts/select_student.sh OUT NAME=MODEL [NAME=MODEL ...]
# $AGENT (default dqn) and $ACTUATOR (default position) select other learners' files, e.g.
# AGENT=rtd3 ACTUATOR=velocity for avt train --learner rtd3's.
set -euo pipefail
out=$1; shift
avt=${AVT:-build/bin/avt}
agent=${AGENT:-dqn}
actuator=${ACTUATOR:-position}
train=$(python3 -c "import json; print(','.join(t['name'] for t in json.load(open('assets/targets/manifest.json'))['targets'] if t['split'] == 'train'))")
mkdir -p "$out"
for candidate in "$@"; do
  name=${candidate%%=*}; model=${candidate#*=}
  for condition in protocol combination blur4 side_lit_camera_noise; do
    case $condition in
      protocol) extra="" ;;
      combination) extra="--perturb noise,delay,blur3" ;;
      blur4) extra="--perturb blur4" ;;
      side_lit_camera_noise) extra="--scene scenes/experiments/illumination/side_lit.json --perturb camera_noise" ;;
    esac
    # shellcheck disable=SC2086
    "$avt" eval --agent "$agent:$model" --actuator "$actuator" --targets "$train" --repeats 1 --seed 900001 $extra \
      --out "$out/${name}_$condition" --resume > "$out/${name}_$condition.log" 2>&1
    echo "$name $condition: $(grep -o 'AEL [0-9.]*.*AER [-0-9.]*' "$out/${name}_$condition.log" | tail -1)"
  done
done
python3 scripts/select_student.py "$out" "$@"
