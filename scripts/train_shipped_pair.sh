#!/usr/bin/env bash
# Retrains the two members of the shipped ensemble (assets/models/convnet_rgbd_ensemble.json)
# side by side, one torch thread each on the 2 cores, with their committed recipes, each stopped
# at the episode its member was taken from; then checks that both reproduce the shipped weights
# byte for byte (scripts/same_weights.py). Goal 4 of issue 9: the wall time of the pair.
#   scripts/train_shipped_pair.sh [OUT]   (default runs/pair; AVT_BIN overrides build/bin/avt)
# Both runs print progress and checkpoint every 10 episodes; rerun with the same OUT after an
# interruption and each resumes (--resume) instead of starting over. A resumed run refills its
# replay from the restored policy, so it trains on but no longer reproduces the weights exactly.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/pair}
avt=${AVT_BIN:-build/bin/avt}
mkdir -p "$out"
recipe=(--net convnet --input rgbd --targets train --reward original --actuator position --eps-decay 150
        --threads 1 --eval-every 25 --validate train --seed 0)
train() {  # name scene episodes
  local resume=(); [ -f "$out/$1/checkpoint.avtdqn" ] && resume=(--resume)
  "$avt" train "${recipe[@]}" --scene "$2" --episodes "$3" --out "$out/$1" "${resume[@]}" > "$out/$1.console.log" 2>&1
}
date -u +%FT%TZ > "$out/started_at.txt"
train previous scenes/experiments/base.json 500 &
train wide scenes/training/wide_starts.json 225 &
wait
date -u +%FT%TZ > "$out/ended_at.txt"
scripts/same_weights.py "$out/previous/models/ep0500.avtdqn" assets/models/convnet_rgbd_previous.avtdqn
scripts/same_weights.py "$out/wide/models/ep0225.avtdqn" assets/models/convnet_rgbd.avtdqn
