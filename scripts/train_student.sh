#!/bin/bash
# The shipped student's recipe (agents/README.md): a DAgger student of oracle:discrete, one
# ConvNet on RGB-D, under randomised perturbations and skies, 40 minutes on one core.
# Usage: scripts/train_student.sh [OUT] [--resume]   (run it under nohup; --resume continues)
set -euo pipefail
out=${1:-runs/student}
shift || true
avt=${AVT:-build/bin/avt}
exec "$avt" train --teacher oracle:discrete --teacher-start 1 --teacher-end 0 --eps-start 0.1 --eps-end 0.05 \
  --eps-decay 100 --episodes 400 --lr 3e-4 --replay 100000 --threads 1 --eval-every 25 --validate train \
  --wall-budget-min 40 --randomise all --out "$out" "$@"
