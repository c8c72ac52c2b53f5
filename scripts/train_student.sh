#!/bin/bash
# The shipped student's recipe (agents/README.md): a DAgger student of oracle:discrete, one
# ConvNet on RGB-D, under randomised perturbations and skies, on one core: 40 minutes, then the
# same run resumed to 75 minutes in all, as the shipped model was made (its validation-best
# model is OUT/model_selected.avtdqn). Run it under nohup; run it again to resume after a kill.
# Usage: scripts/train_student.sh [OUT]
set -euo pipefail
out=${1:-runs/student}
avt=${AVT:-build/bin/avt}
recipe=(--teacher oracle:discrete --teacher-start 1 --teacher-end 0 --eps-start 0.1 --eps-end 0.05 --eps-decay 100
        --lr 3e-4 --replay 100000 --threads 1 --eval-every 25 --validate train --randomise all --out "$out")
resume=(); [ -f "$out/checkpoint.avtdqn" ] && resume=(--resume)
# Phase 1 until its 40 minutes are spent (summary.json is written when a run ends or is stopped).
if [ ! -f "$out/summary.json" ] || python3 -c "import json,sys; sys.exit(json.load(open('$out/summary.json'))['wall_s'] >= 40 * 60)"; then
  "$avt" train "${recipe[@]}" --episodes 400 --wall-budget-min 40 "${resume[@]}"
  resume=(--resume)
fi
"$avt" train "${recipe[@]}" --episodes 600 --wall-budget-min 75 "${resume[@]}"
