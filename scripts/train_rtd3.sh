#!/bin/bash
# The recurrent, continuous row of issue 30 (agents/rtd3/README.md): recurrent TD3 in velocity
# actuation under --randomise all, 45 minutes on one torch thread ($BUDGET_MIN). Extra flags pass
# through: BUDGET_MIN=75 scripts/train_rtd3.sh OUT --resume resumes it, as the shipped run was.
#   scripts/train_rtd3.sh [OUT] [extra avt train flags]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/rtd3}"
shift || true
exec build/bin/avt train --learner rtd3 --actuator velocity --history 8 --batch 32 --update-every 4 --lr 3e-4 \
  --initial 10000 --replay 60000 --eps-start 0.5 --eps-end 0.1 --eps-decay 150 --episodes 3000 --randomise all \
  --threads 1 --eval-every 25 --validate train --wall-budget-min "${BUDGET_MIN:-45}" --out "$out" "$@"
