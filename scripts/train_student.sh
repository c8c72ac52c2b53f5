#!/bin/bash
# The shipped student's recipe (agents/README.md, round 4): a DAgger student of oracle:discrete,
# one ConvNet on RGB-D at 84 px, under randomised perturbations and skies, on one core for 75
# minutes (its validation-best model is OUT/model_selected.avtdqn). Run it under nohup; run it
# again to resume after a kill. RESOLUTION=64 gives round 2's input (64 px); round 2's run itself
# was 40 minutes, then resumed to 75, and a resume refills the replay, so it is not bit for bit.
# Usage: scripts/train_student.sh [OUT]
set -euo pipefail
out=${1:-runs/student}
avt=${AVT:-build/bin/avt}
recipe=(--teacher oracle:discrete --teacher-start 1 --teacher-end 0 --eps-start 0.1 --eps-end 0.05 --eps-decay 100
        --lr 3e-4 --replay 100000 --threads 1 --eval-every 25 --validate train --randomise all
        --resolution "${RESOLUTION:-84}" --episodes 600 --wall-budget-min 75 --out "$out")
resume=(); [ -f "$out/checkpoint.avtdqn" ] && resume=(--resume)
"$avt" train "${recipe[@]}" "${resume[@]}"
