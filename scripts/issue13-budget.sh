#!/usr/bin/env bash
# Issue 13, the budget and credit-assignment experiment (docs/results/issue13-budget.md):
# STAR (attention mixer), QMIX (monotone mixing network) and DQN (uniform mixer: the sum of
# the agents' Q) trained with one budget each — the same episodes, gradient steps and eco
# reward — on the train split of lower-manhattan-weekday at fleet 100, each checkpoint chosen
# on the validation split, then every policy and the baselines on the test split, paired.
# Three times the episodes of issue13-f100.sh: does more budget close STAR's gap to `none`,
# and does STAR's mixer beat the uniform and the QMIX one under an equal budget?
#
#   [EPISODES=30 GRADIENT_STEPS=300 VALIDATE_EVERY=10 SEEDS=10 ECO_WEIGHT=1 \
#    BEGIN=28800 END=30600] scripts/issue13-budget.sh [OUT=out/issue13-budget]
# Needs a torch build: `cargo build --release -p star-cli --features torch --bin star`.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/experiment-env.sh"
OUT="${1:-out/issue13-budget}"
W="${ECO_WEIGHT:-1}"
WINDOW=(--scenario lower-manhattan-weekday --begin "${BEGIN:-28800}" --end "${END:-30600}")
BUDGET=(--episodes "${EPISODES:-30}" --gradient-steps "${GRADIENT_STEPS:-300}"
    --validate-every "${VALIDATE_EVERY:-10}" --validation-seeds 2
    --reward eco --eco-weight "$W")
mkdir -p "$OUT/models"

train() { # KIND
    local kind="$1"
    "$STAR" train --policy "$kind" "${WINDOW[@]}" --fleet 100 --split train "${BUDGET[@]}" \
        --checkpoint "$OUT/train-$kind/$kind" --out "$OUT/train-$kind" > "$OUT/train-$kind.log" 2>&1
    for ext in safetensors json; do
        cp "$OUT/train-$kind/$kind-best.$ext" "$OUT/models/$kind@eco-$W.$ext"
    done
}
pids=()
for kind in star qmix dqn; do
    train "$kind" & pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done # a failed training stops the script
"$STAR" eval --policies "none,gr,ha,star@eco-$W,qmix@eco-$W,dqn@eco-$W" --fleets 100 \
    --seeds "${SEEDS:-10}" --jobs 2 "${WINDOW[@]}" --split test --checkpoints "$OUT/models" \
    --out "$OUT/eval" > "$OUT/eval.log" 2>&1
echo "done: $OUT/eval/table3.md, $OUT/eval/paired.md"
